"""The task's definition: the object vocabulary, room types and zero-shot class splits
(`taxonomy`), the rules an episode is judged by (`rules`: actions, success, reward, the
detection cut, episode lengths) and the classes' word embeddings (`embeddings`)."""
