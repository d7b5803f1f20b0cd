"""Every module of tomcli has a test module named after it, in the folder of its package:
`tomcli/story/names.py` is tested by `tests/story/test_names.py`, a package's `__init__.py` that
holds code by `test_<package>.py` in the package's folder, `tomcli/__main__.py` by `tests/test_main.py`."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "tomcli"
TESTS = ROOT / "tests"

# Packages whose `__init__.py` is only a docstring, or re-exports what their modules define (and
# are tested with): there is nothing of their own to test.
DOCSTRING_ONLY = {
    "tomcli/interfaces/__init__.py",
    "tomcli/interfaces/commands/__init__.py",
    "tomcli/interfaces/draw/__init__.py",
    "tomcli/interfaces/evaluate/__init__.py",
    "tomcli/interfaces/shell/__init__.py",
    "tomcli/interfaces/speech/__init__.py",
    "tomcli/interfaces/speech/sinks/__init__.py",
    "tomcli/language/__init__.py",
    "tomcli/logic/__init__.py",
    "tomcli/logic/engines/general/__init__.py",
    "tomcli/perception/__init__.py",
    "tomcli/planning/__init__.py",
    "tomcli/story/__init__.py",
    "tomcli/story/explain/__init__.py",
    "tomcli/story/questions/__init__.py",
    "tomcli/story/sentences/__init__.py",
}


def where_tested(module: Path) -> Path:
    """Where the tests of `module` (a path under tomcli/) belong."""
    folder = TESTS / module.parent.relative_to(PACKAGE)
    if module.name == "__init__.py":
        return folder / f"test_{module.parent.name}.py"
    return folder / f"test_{module.stem.strip('_')}.py"


def test_every_module_has_a_test_module_named_after_it():
    modules = {path.relative_to(ROOT).as_posix(): path for path in PACKAGE.rglob("*.py")}
    untested = sorted(
        name
        for name, path in modules.items()
        if name not in DOCSTRING_ONLY and not where_tested(path).is_file()
    )
    assert untested == [], "no test module named after: " + ", ".join(untested)


def test_the_list_names_only_modules_that_exist():
    for name in DOCSTRING_ONLY:
        assert (ROOT / name).is_file(), f"{name} is gone: take it off the list"


def test_where_a_module_s_tests_belong():
    assert where_tested(PACKAGE / "story" / "names.py") == TESTS / "story" / "test_names.py"
    assert where_tested(PACKAGE / "__main__.py") == TESTS / "test_main.py"
    engines = PACKAGE / "logic" / "engines"
    assert where_tested(engines / "__init__.py") == TESTS / "logic" / "engines" / "test_engines.py"
