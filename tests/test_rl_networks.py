"""The paper's actor-critic: parameter counts (Table 3), shapes, initialisation."""

import pytest
import torch

from passnav.rl.networks import ActorCritic, count_parameters

PAPER_COUNTS = {1: 277_603, 2: 736_355, 3: 1_129_571, 4: 1_522_787, 5: 1_916_003}


@pytest.mark.parametrize("stack", sorted(PAPER_COUNTS))
def test_parameter_counts_match_paper(stack):
    model = ActorCritic(stack)
    assert count_parameters(model) == PAPER_COUNTS[stack]
    assert count_parameters(model, include_log_std=True) == PAPER_COUNTS[stack] + 2


def test_shapes():
    model = ActorCritic(3)
    obs = torch.rand(4, 1, 50, 150) * 2 - 1
    action, log_prob, entropy, value = model.get_action_and_value(obs)
    assert action.shape == (4, 2)
    assert log_prob.shape == entropy.shape == value.shape == (4,)
    assert model.get_value(obs).shape == (4,)
    assert model.act(obs, deterministic=True).shape == (4, 2)
    assert model.obs_shape == (1, 50, 150)


def test_given_action_is_scored_and_deterministic_act_is_the_mean():
    torch.manual_seed(0)
    model = ActorCritic(2)
    obs = torch.zeros(3, 1, 50, 100)
    action = torch.full((3, 2), 0.5)
    returned, log_prob, _, _ = model.get_action_and_value(obs, action)
    assert torch.equal(returned, action)
    mean = model.actor_mean(model.features(obs))
    expected = torch.distributions.Normal(mean, model.log_std.exp()).log_prob(action).sum(-1)
    assert torch.allclose(log_prob, expected)
    assert torch.allclose(model.act(obs, deterministic=True), mean)


def test_initialisation():
    model = ActorCritic(1)
    for name, param in model.named_parameters():
        if name.endswith("bias"):
            assert torch.count_nonzero(param) == 0, name
    assert torch.equal(model.log_std, torch.zeros(2))
    # orthogonal with gain 0.01: the rows of the mean output are orthonormal * 0.01
    w = model.actor_mean[-1].weight
    assert torch.allclose(w @ w.T, 1e-4 * torch.eye(2), atol=1e-7)
    v = model.critic[-1].weight
    assert torch.allclose(v @ v.T, torch.eye(1), atol=1e-5)


def test_sample_gives_the_numbers_of_get_action_and_value():
    """The lean rollout step draws the same action and scores it identically."""
    torch.manual_seed(3)
    model = ActorCritic(3)
    with torch.no_grad():
        model.log_std.fill_(-0.7)
    obs = torch.rand(4, 1, 50, 150) * 2 - 1
    torch.manual_seed(11)
    a1, lp1, v1 = model.sample(obs)
    torch.manual_seed(11)
    with torch.no_grad():
        a2, lp2, _, v2 = model.get_action_and_value(obs)
    assert torch.equal(a1, a2) and torch.equal(lp1, lp2) and torch.equal(v1, v2)
    assert not torch.equal(a1, model.act(obs))  # sampled, not the mean
