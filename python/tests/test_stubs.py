"""The package's surface: every public name of replan._replan, and every public method and
property of its classes, is declared in python/replan/_replan.pyi (so the stub cannot go stale);
replan.__all__ names only what exists."""

import ast
import inspect
import os

import pytest

import replan
import replan._replan as ext
from conftest import REPO

STUB = os.path.join(REPO, "python", "replan", "_replan.pyi")


def declared(body):
    """Names a stub body declares: classes, functions, annotated and plain assignments."""
    names = {}
    for node in body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            names[node.name] = node
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names[node.target.id] = node
        elif isinstance(node, ast.Assign):
            for t in node.targets:
                if isinstance(t, ast.Name):
                    names[t.id] = node
    return names


@pytest.fixture(scope="module")
def stub():
    if not os.path.exists(STUB):
        pytest.skip(f"no stub file yet ({STUB})")
    with open(STUB) as f:
        return declared(ast.parse(f.read(), STUB).body)


def public_names(obj):
    return sorted(n for n in dir(obj) if not n.startswith("_"))


def test_every_module_name_is_in_the_stub(stub):
    missing = [n for n in public_names(ext) if n not in stub]
    assert not missing, f"replan._replan names missing from {STUB}: {missing}"
    assert "__version__" in stub


def test_every_stub_name_exists(stub):
    extra = [n for n in stub if not n.startswith("_") and n[0].islower() and not hasattr(ext, n)
             and isinstance(stub[n], ast.FunctionDef)]
    assert not extra, f"functions in the stub that replan._replan lacks: {extra}"


CLASSES = sorted(n for n in public_names(ext) if inspect.isclass(getattr(ext, n))
                 and not issubclass(getattr(ext, n), BaseException))


@pytest.mark.parametrize("cls", CLASSES)
def test_every_class_member_is_in_the_stub(stub, cls):
    node = stub.get(cls)
    assert isinstance(node, ast.ClassDef), f"{cls} is not a class in the stub"
    members = declared(node.body)
    own = [n for n in vars(getattr(ext, cls)) if not n.startswith("_")]
    missing = [n for n in own if n not in members]
    assert not missing, f"{cls} members missing from the stub: {missing}"
    extra = [n for n in members if not n.startswith("_") and not hasattr(getattr(ext, cls), n)]
    assert not extra, f"{cls} members in the stub that the class lacks: {extra}"


def test_error_is_declared_a_value_error(stub):
    node = stub["Error"]
    assert isinstance(node, ast.ClassDef)
    assert any(isinstance(b, ast.Name) and b.id == "ValueError" for b in node.bases)


def test_all_is_complete_and_exists():
    for name in replan.__all__:
        assert hasattr(replan, name), name
    public_ext = [n for n in public_names(ext)]
    missing = [n for n in public_ext if n not in replan.__all__]
    assert not missing, f"replan._replan names not re-exported in replan.__all__: {missing}"
    assert replan.__version__ == ext.__version__ and replan.__version__


def test_docstrings():
    for name in public_names(ext):
        obj = getattr(ext, name)
        if callable(obj) and not (inspect.isclass(obj) and issubclass(obj, BaseException)):
            assert (obj.__doc__ or "").strip(), f"{name} has no docstring"
