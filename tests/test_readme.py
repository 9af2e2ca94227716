"""The README's examples run as written."""

import re
from pathlib import Path

from powerbond.modelfile import loads_graph
from powerbond.simulation.model import Model

README = (Path(__file__).parent.parent / "README.md").read_text()


def blocks(language):
    return re.findall(rf"```{language}\n(.*?)```", README, flags=re.S)


def test_readme_model_file_loads_and_simulates():
    (text,) = blocks("yaml")
    graph, settings = loads_graph(text)
    result = Model(graph, settings=settings).simulate()
    assert result.t[-1] == 5.0 and result.method == "rk4"
    # the road moves the body
    assert abs(result["body.p"]).max() > 0


def test_readme_python_example_runs(tmp_path, monkeypatch):
    (code,) = [b for b in blocks("python") if "powerbond.load" in b]
    monkeypatch.chdir(Path(__file__).parent.parent)
    namespace: dict = {}
    exec(compile(code, "README.md", "exec"), namespace)  # safe: the project's own README, not user input
    assert namespace["result"].t[-1] == 5.0
    assert namespace["linear"].A.shape == (4, 4)
