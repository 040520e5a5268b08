"""Entry point that LeRobot's plugin loader imports by distribution name; the code lives in `lerobot_swarmbc`."""

from lerobot_swarmbc import *  # noqa: F401,F403
