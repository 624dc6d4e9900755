"""Sampled block diagrams and the DC-motor case study."""

import html as _html

from . import _zplane

Diagram = _zplane.Diagram
Reduction = _zplane.Reduction


class Motor:
    """The DC-motor case study of the seeds (the project's A-1..C-1, the
    exam's problems 1-6), with parameters changed by name:
    ``Motor(Rp="5.2")``. Values given as strings are exact decimals. The
    study is derived once, when the motor is made; ``quantities``,
    ``table()`` and ``report_html()`` all read it.

    ``quantities`` maps each derived quantity's name (``"A2.b1"``,
    ``"B3.wn"``) to a dict with ``value`` (float or list), ``text``,
    ``latex``, ``unit``, ``id`` (the golden file's key) and ``seed`` (what
    the seeds print and whether it agrees).
    """

    def __init__(self, **set):
        self._m = _zplane.Motor(**set)
        self._json = self._m.to_json()
        self.quantities = self._json["quantities"]
        self.params = self._json["motor"]

    def __getitem__(self, name):
        return self.quantities[name]["value"]

    def to_json(self):
        """Everything ``zplane motor --json`` prints."""
        return self._json

    def table(self):
        """The text table of ``zplane motor``."""
        return self._m.table()

    def report_html(self):
        """The self-contained HTML report of ``zplane motor --out``."""
        return self._m.report_html()

    def __repr__(self):
        return f"<Motor: {len(self.quantities)} derived quantities>"

    def _repr_html_(self):
        rows = "".join(
            f"<tr><td>{_html.escape(k)}</td><td>{_html.escape(str(q['text']))}</td>"
            f"<td>{_html.escape(q.get('unit') or '')}</td></tr>"
            for k, q in self.quantities.items()
        )
        return f"<table><tr><th>name</th><th>value</th><th>unit</th></tr>{rows}</table>"


def motor(**set):
    """The DC-motor study: ``zplane.motor()["A2.b1"]``."""
    return Motor(**set)


__all__ = ["Diagram", "Motor", "Reduction", "motor"]
