"""Scenes as files: loading a generated room (`scene`) and the scene sets that declare which
rooms exist (`scene_sets`). Looking a scene up only resolves; it never generates (that is
`cirn_mj.scenegen.prepare`, called by the entry points)."""
