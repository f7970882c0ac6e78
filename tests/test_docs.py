"""The user's guide builds with warnings as errors (about 12 s), from the
docs/ pages, the notebooks with their stored outputs and the API
docstrings: a broken page, reference or docstring fails the tests."""
import subprocess
import sys
from pathlib import Path

TOP = Path(__file__).resolve().parents[1]


def test_docs_build_without_warnings(tmp_path):
    done = subprocess.run(
        [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b",
         "html", str(TOP / "docs"), str(tmp_path)],
        capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-3000:]
    api = (tmp_path / "api" / "index.html").read_text()
    for name in ("release_test", "backbone", "modal_analysis"):
        assert name in api
    tutorial = (tmp_path / "tutorials" / "03_backbone.html").read_text()
    assert "<img" in tutorial            # the stored figure is shown


def test_validation_record_is_complete():
    """Every validation mark names its reference, quantity and tolerance;
    the record lists at least the model parts the README says are
    validated (beam, rotating terms, airloads, inflow, friction laws,
    describing functions, estimators, energy, peers, offsets, backbone)."""
    sys.path.insert(0, str(TOP / "tools"))
    import validation_record
    rows = validation_record.records()
    assert len(rows) >= 18
    for name, test, mark in rows:
        for field in ("reference", "quantity", "tolerance"):
            assert mark.get(field), f"{name}::{test} has no {field}"
    files = {name for name, _, _ in rows}
    for part in ("test_cantilever.py", "test_aero.py", "test_inflow.py",
                 "test_friction_laws.py", "test_describing.py",
                 "test_identification.py", "test_energy.py",
                 "test_peer_pybmodes.py", "test_offsets.py",
                 "test_backbone.py"):
        assert part in files


def _api_functions():
    """The functions of the API reference page (docs/api/index.md)."""
    import importlib
    import inspect
    import re
    text = (TOP / "docs" / "api" / "index.md").read_text()
    found = []
    for module, members in re.findall(
            r"automodule:: (\S+)\n\s+:members:(.*)", text):
        mod = importlib.import_module(module)
        names = [n.strip() for n in members.split(",") if n.strip()] or [
            n for n, f in vars(mod).items() if not n.startswith("_")
            and inspect.isfunction(f) and f.__module__ == module]
        found += [(f"{module}.{n}", getattr(mod, n)) for n in names
                  if inspect.isfunction(getattr(mod, n))]
    return found


def test_api_functions_document_every_parameter_with_units():
    """One docstring style (numpy's "Parameters" section) for every
    function of the API page; every parameter has its entry, and every
    number that is not a count (``float``, ``array_like``) its unit in
    brackets ([-] for a ratio)."""
    import inspect
    import re
    functions = _api_functions()
    assert len(functions) >= 20
    problems = []
    for name, function in functions:
        params = [p for p in inspect.signature(function).parameters]
        if not params:
            continue
        doc = inspect.getdoc(function)
        if "Parameters\n----------\n" not in doc:
            problems.append(f"{name}: no Parameters section")
            continue
        section = doc.split("Parameters\n----------\n", 1)[1]
        section = re.split(r"\n\n[A-Z][a-z]+\n-+\n", section)[0]
        entries = {}
        for block in re.split(r"\n(?=\S)", section):
            head, _, body = block.partition("\n")
            names, _, kind = head.partition(" : ")
            for n in names.split(","):
                entries[n.strip()] = (kind, body)
        for p in params:
            if p not in entries:
                problems.append(f"{name}: no entry for '{p}'")
                continue
            kind, body = entries[p]
            numeric = re.match(r"(float|array_like)", kind)
            if numeric and not re.search(r"\[[^\]]*\]", body):
                problems.append(f"{name}: '{p}' ({kind}) has no unit")
    assert not problems, "\n".join(problems)
