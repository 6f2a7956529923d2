"""Training CIRN and SSNet: the run's settings (`config`), the A2C loop on the vector env
(`loop`) and shipping a run's kept checkpoint (`shipping`)."""
