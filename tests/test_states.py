"""The CIRN and SSNet state builders on hand-made detections."""

from __future__ import annotations

import numpy as np
import pytest

from cirn_mj.agents.ssnet import ssnet_vocabulary
from cirn_mj.agents.states import CIRN_ROWS, class_boxes, cirn_state, similarity_table, ssnet_state
from cirn_mj.tasks import load_suite
from cirn_mj.spec.taxonomy import CLASS_ID, VOCABULARY

V = len(VOCABULARY)


def batch(views: list[list[tuple[int, tuple[int, int, int, int]]]], target: list[int], k: int = 48) -> dict:
    """Observations of B views, each a list of (class id, box)."""
    b = len(views)
    class_id = np.full((b, k), -1, dtype=np.int32)
    boxes = np.zeros((b, k, 4), dtype=np.int32)
    count = np.zeros(b, dtype=np.int64)
    for i, view in enumerate(views):
        for j, (c, box) in enumerate(view):
            class_id[i, j], boxes[i, j] = c, box
        count[i] = len(view)
    return {"class_id": class_id, "boxes": boxes, "count": count, "target": np.array(target)}


def toy_similarity(values: dict[int, float], target: int) -> np.ndarray:
    sim = np.zeros((V, V), dtype=np.float32)
    for c, s in values.items():
        sim[target, c] = s
    return sim


def test_union_box_of_several_instances_and_normalisation():
    obs = batch([[(3, (0, 0, 30, 60)), (7, (150, 150, 300, 300)), (3, (90, 30, 150, 90))]], [0])
    g = class_boxes(obs["class_id"], obs["boxes"], obs["count"], V, image_size=300)
    assert g.cls.tolist() == [3, 7] and g.row.tolist() == [0, 0]
    # class 3: union (0, 0)-(150, 90) -> centre (75, 45), area 150 * 90
    np.testing.assert_allclose([g.xc[0], g.yc[0], g.area[0]], [75 / 300, 45 / 300, 150 * 90 / 300 ** 2], rtol=1e-6)
    np.testing.assert_allclose([g.xc[1], g.yc[1], g.area[1]], [0.75, 0.75, 0.25], rtol=1e-6)


def test_cirn_rows_ranked_by_similarity_with_h_flag_and_padding():
    target = 5
    sim = toy_similarity({5: 1.0, 10: 0.2, 11: 0.9, 12: -0.3}, target)
    obs = batch([[(10, (0, 0, 10, 10)), (12, (0, 0, 20, 20)), (5, (100, 100, 200, 200)),
                  (11, (30, 30, 60, 60))]], [target])
    state = cirn_state(obs, sim)
    assert state.shape == (1, CIRN_ROWS, 5) and state.dtype == np.float32
    np.testing.assert_allclose(state[0, :4, 1], [1.0, 0.9, 0.2, -0.3])
    assert state[0, :4, 0].tolist() == [1.0, 0.0, 0.0, 0.0]  # h: only the target class
    np.testing.assert_allclose(state[0, 0, 2:], [0.5, 0.5, 1 / 9], rtol=1e-6)
    assert not state[0, 4:].any(), "rows past the detected classes are zero"


def test_cirn_ties_go_to_the_lower_class_id_and_top_20_are_kept():
    target = 0
    values = {c: 0.5 for c in range(30, 60)}  # 30 classes, all the same similarity
    values[70] = 0.8
    sim = toy_similarity(values, target)
    view = [(c, (c, 0, c + 5, 5)) for c in range(59, 29, -1)] + [(70, (0, 0, 1, 1))]
    state = cirn_state(batch([view], [target], k=48), sim)
    np.testing.assert_allclose(state[0, 0, 1], 0.8)
    # the 19 other rows are the lowest class ids of the tie, in ascending order
    xc = state[0, 1:, 2] * 300
    np.testing.assert_allclose(xc, np.arange(30, 49) + 2.5, rtol=1e-6)


def test_cirn_batch_rows_are_independent_and_empty_views_are_zero():
    sim = similarity_table()
    a = batch([[(1, (0, 0, 10, 10)), (40, (20, 20, 40, 40))]], [CLASS_ID["Mug"]])
    both = batch([[], [(1, (0, 0, 10, 10)), (40, (20, 20, 40, 40))]], [CLASS_ID["Apple"], CLASS_ID["Mug"]])
    sa, sb = cirn_state(a, sim), cirn_state(both, sim)
    assert not sb[0].any()
    np.testing.assert_array_equal(sa[0], sb[1])


def test_similarities_are_the_embeddings_cosines():
    from cirn_mj.spec.embeddings import load_embeddings

    sim = similarity_table()
    e = load_embeddings()
    assert sim[CLASS_ID["Mug"], CLASS_ID["Cup"]] == pytest.approx(e.cosine("Mug", "Cup"), abs=1e-6)
    np.testing.assert_allclose(np.diag(sim), 1.0, atol=1e-6)


def test_ssnet_fixed_order_without_unseen_classes():
    suite = load_suite("zs-18-4")
    vocab = np.array(ssnet_vocabulary(suite))
    assert len(vocab) == V - 4 and CLASS_ID["Laptop"] not in vocab and CLASS_ID["Mug"] in vocab
    assert (np.diff(vocab) > 0).all(), "vocabulary order"
    sim = similarity_table()
    target = CLASS_ID["Mug"]
    obs = batch([[(CLASS_ID["Laptop"], (0, 0, 300, 300)), (CLASS_ID["Cup"], (0, 0, 30, 30)),
                  (CLASS_ID["Cup"], (270, 270, 300, 300))]], [target])
    state = ssnet_state(obs, sim, vocab)
    assert state.shape == (1, V - 4, 5)
    cup = int(np.flatnonzero(vocab == CLASS_ID["Cup"])[0])
    np.testing.assert_allclose(state[0, cup], [1.0, 0.5, 0.5, 1.0, sim[target, CLASS_ID["Cup"]]], rtol=1e-6)
    # the unseen Laptop's detection is gone: only Cup is present
    assert state[0, :, 0].sum() == 1.0
    np.testing.assert_allclose(state[0, :, 4], sim[target, vocab], rtol=1e-6)
