"""The browser viewer for episodes (viser), live agents and episode videos.

- `records`: the one reader of `episodes.jsonl` (what `cirn-mj eval` writes);
- `frames`: each step's ego RGB (rendered on demand), boxes and CIRN state, kept per episode;
- `observed`: what the agent of a run observed (its perception model replayed from the
  record's episode seed) and where it stood (the record's continuous poses, if any);
- `room`: the scene on a viser server as a few merged meshes (mjviser's geom conversions),
  ceiling hidden, near walls cut away;
- `overlay`: the episode over the room (path, agent, goals, camera frustum with its frame);
- `panel`: the side panel's texts, state heatmap and picker filters;
- `server`: the viewer (`EpisodeViewer`) and its server on 127.0.0.1;
- `live`: an agent's episodes streamed into the viewer as they run;
- `video`, `topdown`: episode videos (ego view beside a top-down map);
- `export`: `.viser` recordings and serving them with viser's static client;
- `browser`, `bench`, `screenshot`: headless Chromium for the tests, timings and the README picture;
- `cli`: `cirn-mj view`, `cirn-mj video`, `cirn-mj bench-view`.
"""
