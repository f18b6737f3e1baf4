"""passnav: train and test a vision-only drone pilot that flies narrow passages."""

__version__ = "0.1.0"


def _register() -> None:
    import gymnasium as gym

    if "passnav/PassageNav-v0" not in gym.registry:
        gym.register(id="passnav/PassageNav-v0", entry_point="passnav.env:PassageNavEnv")


_register()
