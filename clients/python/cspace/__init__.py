"""Python client of cspace-server: configuration-space obstacles and paths.

Pure Python (standard library); numpy arrays in and out when numpy is
installed. See clients/python/README.md.
"""

from .client import Client, read_ros_map, sdf_obstacle
from .errors import *  # noqa: F401,F403  (one class per problem type)
from .errors import PROBLEM_CLASSES, CspaceError, FieldError, TransportError, UnexpectedResponse
from .types import (HAVE_NUMPY, Cspace2d, Cspace3d, Minkowski2d, Minkowski3d, Plan, PlanSe2, Polygon,
                    Polytope, Query, Scene, SceneList, arc, bspline, capsule, curved, disk,
                    line, rounded)

__version__ = "0.1.0"
