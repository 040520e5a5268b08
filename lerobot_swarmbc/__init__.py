"""SwarmBC."""
