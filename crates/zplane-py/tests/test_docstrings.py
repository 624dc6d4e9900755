"""The examples in the package's docstrings run (doctest)."""

import doctest

import pytest

import zplane
from zplane import _convert, _diagram, _stability, _tf


@pytest.mark.parametrize("module", [zplane, _convert, _diagram, _stability, _tf])
def test_docstring_examples(module):
    r = doctest.testmod(module, raise_on_error=False)
    assert r.failed == 0
    if module in (zplane, _stability, _tf):
        assert r.attempted > 0
