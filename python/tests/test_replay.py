"""jist.run(..., replay=) and jist.execute(plan, replay=): one self-contained HTML page."""
import html.parser
import json
import re

import pytest

import jist

PICK = dict(robot="iiwa14", gripper="parallel", scene="table", seed=2)
ITERATIONS = 300


class _Page(html.parser.HTMLParser):
    """The page's external references (script src, link href, img src, ...) and its inline
    scripts."""

    def __init__(self):
        super().__init__()
        self.references, self.scripts, self._in = [], [], None

    def handle_starttag(self, tag, attrs):
        for name, value in attrs:
            if name in ("src", "href") and value:
                self.references.append((tag, value))
        if tag == "script":
            self._in = dict(attrs)
            self.scripts.append([self._in, ""])

    def handle_endtag(self, tag):
        if tag == "script":
            self._in = None

    def handle_data(self, data):
        if self._in is not None:
            self.scripts[-1][1] += data


def _read(path):
    page = _Page()
    text = path.read_text()
    page.feed(text)
    return text, page


def test_a_run_writes_one_page_with_the_motion_and_no_external_reference(tmp_path, cache_dir):
    out = tmp_path / "run.html"
    r = jist.run(**PICK, iterations=ITERATIONS, cache_dir=cache_dir, replay=out)
    assert r.success, r.reason
    assert r.replay == str(out)
    assert r.figures["renders"]["replay"] == str(out)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run.html"]  # one file, nothing beside

    text, page = _read(out)
    assert page.references == []  # no script src, link href, image or frame
    code = "".join(body for attrs, body in page.scripts if attrs.get("type") != "application/json")
    assert "fetch(" not in code and "XMLHttpRequest" not in code.replace("XMLHttpRequest.DONE", "")
    assert not re.search(r"""import\s*\(\s*['"]https?:""", code)
    assert not re.search(r"""(src|href)\s*=\s*['"]?https?://""", text)

    data = json.loads(next(body for attrs, body in page.scripts
                           if attrs.get("id") == "jist-replay-data"))
    assert data["format"] == "jist-replay/1"
    motion = data["motion"]
    duration = r.execution["sim_time"]
    assert motion["time"][0] == 0 and motion["time"][-1] == pytest.approx(duration, abs=1e-3)
    assert len(motion["time"]) >= 30 * duration  # 30 Hz and the key moments
    assert len(motion["pose"]) == 7 * len(motion["bodies"]) * len(motion["time"])
    roles = {b["role"] for b in data["bodies"]}
    assert {"robot", "target", "scene"} <= roles
    robot = [i for i in motion["bodies"] if data["bodies"][i]["role"] == "robot"]
    n, k, frames = len(motion["bodies"]), motion["bodies"].index(robot[-1]), len(motion["time"])
    first = motion["pose"][7 * k: 7 * k + 3]
    last = motion["pose"][7 * ((frames - 1) * n + k): 7 * ((frames - 1) * n + k) + 3]
    assert first != last  # the hand moved
    assert [p["phase"] for p in data["phases"]] == [p["phase"] for p in r.execution["phases"]]
    assert [k["name"] for k in data["keys"]] == ["start", "pregrasp", "grasp", "lift", "end"]
    assert data["verdict"]["success"] is True and data["verdict"]["summary"] == r.reason
    assert len(data["goals"]) == r.plan.goals.shape[0]
    assert len(data["tcp_path"]) >= 3 * len(r.plan.path)


def test_execute_writes_the_replay_of_a_saved_plan(tmp_path, cache_dir):
    p = jist.plan(**PICK, iterations=ITERATIONS, cache_dir=cache_dir)
    out = tmp_path / "again.html"
    r = jist.execute(p, replay=str(out))
    assert r.replay == str(out)
    text, page = _read(out)
    assert page.references == []
    assert '"format":"jist-replay/1"' in text


@pytest.mark.parametrize("where", ["missing/run.html", "."])
def test_a_bad_replay_path_raises_value_error_before_planning(tmp_path, cache_dir, where):
    with pytest.raises(ValueError, match="replay"):
        jist.run(**PICK, iterations=ITERATIONS, cache_dir=cache_dir,
                 replay=str(tmp_path / where))
