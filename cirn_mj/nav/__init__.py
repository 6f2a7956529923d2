"""Navigating a scene: the grid navigation graph whose MoveAhead edges MuJoCo's collisions
decide (`navgraph`), the per-scene caches of every state's detections (`navcache`) and the
episodes sampled over them (`episodes`)."""
