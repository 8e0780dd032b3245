"""A family check's result as JUnit XML (``voxline check --family ... --junit FILE``).

The line report's layout (:mod:`.junit`): one ``<testsuite>``; a ``verdict``
case (failed unless the target conforms), one case per corner policy (or the
supercover), one for the target's own failures, one for determinism, one for
the coverage, one per property. With ``--corners auto`` a policy the target
does not follow is *skipped* with its counterexample: only the verdict fails.
A property that does not hold, and an incomplete coverage, are skipped with
the reason. Standard library only.
"""

from __future__ import annotations

from xml.etree import ElementTree as ET

from voxline.conformance import report
from voxline.conformance.family import FamilyResult
from voxline.conformance.family_report import (
    _property_text,
    counterexample_lines,
    policy_name,
    verdict_text,
)
from voxline.conformance.junit import _legal


def _case(suite: ET.Element, name: str, classname: str) -> ET.Element:
    return ET.SubElement(suite, "testcase", name=name, classname=classname)


def _fail(case: ET.Element, message: str, kind: str, text: str) -> int:
    ET.SubElement(case, "failure", message=message, type=kind).text = text
    return 1


def suite_of(r: FamilyResult) -> ET.Element:
    """The ``<testsuite>`` element of one family result."""
    classname = f"voxline.check.{r.family}.{r.target}"
    suite = ET.Element("testsuite", name=f"voxline check --family {r.family} {r.target}")
    failures = 0
    case = _case(suite, "verdict", classname)
    if r.verdict != "conforms":
        m = r.counterexample
        failures += _fail(case, verdict_text(r), r.verdict,
                          "\n".join(counterexample_lines(m)) if m else verdict_text(r))
    for c in r.scope:
        case = _case(suite, policy_name(r, c), classname)
        m = r.mismatches[c]
        if m is not None and r.corners == "auto" and r.family == "walk":
            ET.SubElement(case, "skipped", message=f"does not follow {policy_name(r, c)} "
                          "(--corners auto: only the verdict fails)").text = "\n".join(
                              counterexample_lines(m))
        elif m is not None:
            failures += _fail(case, f"does not conform to {policy_name(r, c)}",
                              "nonconforming", "\n".join(counterexample_lines(m)))
        elif not r.compared[c]:
            ET.SubElement(case, "skipped", message="no answer compared")
    case = _case(suite, "target answers every request", classname)
    if r.failed or r.unavailable:
        failures += _fail(case, verdict_text(r), "target-failure",
                          "\n".join(report._failure_lines(r)) or r.unavailable)  # type: ignore[arg-type]  # noqa: SLF001
    case = _case(suite, "deterministic", classname)
    if r.nondeterministic is not None:
        found = r.nondeterministic
        failures += _fail(case, "an answer changed when asked again", "nondeterministic",
                          f"p {list(found.p)} q {list(found.q)}")
    elif not r.rechecked:
        ET.SubElement(case, "skipped", message="not checked")
    case = _case(suite, "coverage", classname)
    covered = report.coverage_text(r)  # type: ignore[arg-type]
    if covered != "every band and shape class covered":
        ET.SubElement(case, "skipped", message=covered)
    for name, prop in r.properties.items():
        case = _case(suite, f"property: {name}", classname)
        if prop.holds is not True:
            ET.SubElement(case, "skipped", message=_property_text(prop))
    suite.set("tests", str(len(suite.findall("testcase"))))
    suite.set("failures", str(failures))
    suite.set("errors", "0")
    suite.set("skipped", str(len(suite.findall("testcase/skipped"))))
    suite.set("time", f"{r.seconds:.3f}")
    return suite


def document(r: FamilyResult) -> str:
    """The XML text of a ``<testsuites>`` holding the suite of ``r``."""
    root = ET.Element("testsuites", name="voxline check")
    root.append(suite_of(r))
    _legal(root)
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"
