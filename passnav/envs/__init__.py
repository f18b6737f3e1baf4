"""The Gymnasium env: PassageNavEnv, its config, reward and image noise, and ENV_ID."""
