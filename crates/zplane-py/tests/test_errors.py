"""Bad input raises zplane's exceptions (ValueError subclasses), with the
position of a parse error; nothing ends the interpreter."""

import pytest

import zplane


def test_hierarchy():
    for e in (zplane.ParseError, zplane.LimitError, zplane.InternalError):
        assert issubclass(e, zplane.ZplaneError)
    assert issubclass(zplane.ZplaneError, ValueError)


def test_parse_error_has_the_position():
    with pytest.raises(zplane.ParseError) as e:
        zplane.jury("z^2 + * 3")
    assert e.value.input == "z^2 + * 3"
    assert e.value.start == 6  # the '*' at byte 6
    assert "^" in str(e.value).splitlines()[-1]


def test_undeclared_parameter_is_a_parse_error():
    with pytest.raises(zplane.ParseError):
        zplane.jury("z^2 + K z + 0.5")


@pytest.mark.parametrize(
    "bad",
    ["", "   ", "z^", "((z", "z^2 + nan", "z^2 + inf", "\x00", "z" * 100, "1/0", "z^-1000000000000"],
)
def test_bad_strings_raise(bad):
    with pytest.raises(zplane.ZplaneError):
        zplane.stability(bad)


def test_nan_coefficient_raises():
    with pytest.raises(zplane.ZplaneError, match="finite"):
        zplane.jury([1.0, float("nan"), 0.5])


def test_huge_degree_is_a_limit_error():
    with pytest.raises(zplane.LimitError, match="degree limit"):
        zplane.stability("z^5000 - 0.5")
    with pytest.raises(zplane.ParseError, match="exponent too large"):
        zplane.stability("z^100000 - 0.5")  # the parser's own bound
    with pytest.raises(zplane.LimitError):
        zplane.stability("z" * 2_000_000)


def test_bad_param_names():
    with pytest.raises(zplane.ZplaneError, match="parameter name"):
        zplane.jury("z^2 + K", params=["z"])
    with pytest.raises(zplane.ZplaneError, match="twice"):
        zplane.jury("z^2 + K", params=["K", "K"])
