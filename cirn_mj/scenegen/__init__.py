"""Procedural MJCF rooms: a pipeline of named stages from a seed to a settled scene."""

from cirn_mj.scenegen.canonical import canonical_scenes, generate_canonical
from cirn_mj.scenegen.pipeline import GENERATOR_VERSION, GeneratedScene, generate_scene, write_scene

__all__ = ["GENERATOR_VERSION", "GeneratedScene", "canonical_scenes", "generate_canonical",
           "generate_scene", "write_scene"]
