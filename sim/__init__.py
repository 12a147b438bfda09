"""The MuJoCo backend: world files to MJCF, the robot, its controllers and ground truth.

Only this package imports ``mujoco`` and ``ruckig``.
"""

import os

# MuJoCo picks its GL backend when first imported; headless rendering fails without this.
os.environ.setdefault("MUJOCO_GL", "egl")
