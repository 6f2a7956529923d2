"""The environments: `ObjectNavEnv` (gymnasium, online or cached, `env`) and
`VectorObjectNavEnv` (N cached episodes stepped at once in numpy, for training; `vector_env`)."""
