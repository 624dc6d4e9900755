"""Block diagrams and the motor study from Python, against the golden file."""

import pytest

import zplane
from conftest import DIAGRAMS, rel_close


def test_example_4_3_4_symbolic():
    d = zplane.Diagram.parse((DIAGRAMS / "4.3.4.zpd").read_text())
    r = d.reduce()
    # The textbook's Y(z)/U(z) = G(z)/(1 + G(z)H(z)), here over U*(z).
    assert "G(z)" in str(r) and "GH" not in str(r).replace("G(z)H(z)", "")
    assert r._repr_latex_().startswith("$$")


def test_example_4_3_4_numeric(golden):
    # Golden 002.4.3.4: Y/U = z(z-1)/(2z^2 - (1 + e^{-T})z + e^{-T}) at
    # T = 0.1, i.e. num [0.5, -0.5, 0], den [1, -(1+e^-0.1)/2, e^-0.1/2].
    g = golden["002.4.3.4"]["expected"]
    d = zplane.Diagram.parse((DIAGRAMS / "4.3.4-numeric.zpd").read_text())
    p = d.reduce().pulse_tf()
    num, den = p["numeric"]
    lead = den[0]
    num = [x / lead for x in num]
    den = [x / lead for x in den]
    want_num = [x for x in g["num"]]
    while want_num and want_num[-1] == 0 and len(want_num) > len(num):
        want_num.pop()  # trailing z^0 zero: z(z - 1) = z^2 - z
    assert len(den) == len(g["den"])
    for a, b in zip(den, g["den"]):
        assert rel_close(a, b, 1e-6) or abs(a - b) < 1e-12
    for a, b in zip(num, want_num):
        assert rel_close(a, b, 1e-6) or abs(a - b) < 1e-12


def test_diagram_parse_error_has_line_and_column():
    with pytest.raises(zplane.ParseError) as e:
        zplane.Diagram.parse("input R\nblock G R = 1/(s +\noutput Y G")
    assert e.value.line == 2


def test_motor_a2_b3(golden):
    m = zplane.motor()
    q = m.quantities
    by_id = {v["id"]: v for v in q.values()}
    for key in ["000.A2.Rp_over_Lp", "000.A2.exp", "000.A2.gain"]:
        g = golden[key]
        assert rel_close(by_id[key]["value"], g["expected"], g["tolerance"]["rel"]), key
    assert "A1.T_over_Jm" in q
    assert m.table().startswith("name")
    assert "<html" in m.report_html()[:200].lower()


def test_motor_set_changes_parameters():
    # Rp/Lp = 5.2/0.0043 with Rp = 5.2 (closed form, twice the seed's).
    m = zplane.motor(Rp="5.2")
    by_id = {v["id"]: v for v in m.quantities.values()}
    assert rel_close(by_id["000.A2.Rp_over_Lp"]["value"], 5.2 / 0.0043, 1e-12)
    with pytest.raises(zplane.ZplaneError):
        zplane.motor(Xx="1")


def test_motor_views_show_the_same_numbers():
    # One study backs the JSON, the table and the report: the table's row of
    # B1.wn prints the JSON's text of it (golden 000.B1.wn = 551.2494617).
    m = zplane.motor()
    wn = m.quantities["B1.wn"]
    assert rel_close(wn["value"], 551.2494617, 1e-9)
    row = next(line for line in m.table().splitlines() if line.startswith("B1.wn "))
    assert wn["text"] in row
    assert m.to_json()["quantities"]["B1.wn"] == wn


def test_motor_that_overflows_is_an_error_not_nan():
    # T = 1000 s: e^{-T Rp/Lp} underflows and B-2 divides by it; the study
    # refuses the values that are not finite, as `zplane motor --set T=1000`.
    with pytest.raises(zplane.ZplaneError, match="not finite"):
        zplane.motor(T="1000")
