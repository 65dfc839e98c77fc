"""Every shipped diagram's logged results, bit for bit as recorded before the core was
split into layers (``tests/data/golden/results.json``, see ``tests/golden_results.py``)."""
import json

import pytest

from golden_results import BACKENDS, GOLDEN, ROOT, diagram_files, fingerprint

RECORDED = json.loads(GOLDEN.read_text())


def test_every_shipped_diagram_has_a_recorded_fingerprint():
    assert sorted(RECORDED) == sorted(str(p.relative_to(ROOT)) for p in diagram_files())


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("path", diagram_files(), ids=lambda p: str(p.relative_to(ROOT)))
def test_results_are_bit_identical_to_the_recorded_ones(path, backend, tmp_path):
    now = fingerprint(path, backend, tmp_path)
    then = RECORDED[str(path.relative_to(ROOT))][backend]
    changed = sorted(k for k in set(now) | set(then) if now.get(k) != then.get(k))
    assert not changed, f"changed: {changed[:5]} (last values then/now: " + \
        f"{[(then.get(k), now.get(k)) for k in changed[:3]]})"
