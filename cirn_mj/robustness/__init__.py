"""The robustness track's two axes: what the agent observes of the ground-truth detections
(`perception`, with its compiled `noise_kernel`) and how an action moves it (`motion`:
grid, noisy, physics)."""
