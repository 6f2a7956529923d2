"""Seeing a scene: the off-screen GL backend (`gl`), the agent's ego camera rendering RGB,
depth and segmentation (`sim`), segmentation into detection boxes (`detections` and its
compiled kernels) and pictures of scenes (`pictures`)."""
