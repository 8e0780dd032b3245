"""A float64 check's result as JUnit XML (``voxline check --endpoints float64 --junit FILE``).

The family report's layout (:mod:`.family_junit`): one ``<testsuite>``; a
``verdict`` case (failed unless the target conforms), one case per policy in
scope, one for the target's own failures, one for determinism, one for the
coverage. With ``auto`` a policy the target does not follow is *skipped* with
its counterexample (only the verdict fails); with a policy asked for, that
policy's case fails. An incomplete coverage is skipped with the reason.
"""

from __future__ import annotations

from xml.etree import ElementTree as ET

from voxline.conformance.junit import _legal
from voxline.conformance.real_check import RealResult
from voxline.conformance.real_report import _policy, counterexample_lines, verdict_text


def _case(suite: ET.Element, name: str, classname: str) -> ET.Element:
    return ET.SubElement(suite, "testcase", name=name, classname=classname)


def _fail(case: ET.Element, message: str, kind: str, text: str) -> int:
    ET.SubElement(case, "failure", message=message, type=kind).text = text
    return 1


def suite_of(r: RealResult) -> ET.Element:
    """The ``<testsuite>`` element of one float64 result."""
    classname = f"voxline.check.float64.{r.family}.{r.target}"
    suite = ET.Element("testsuite", name=f"voxline check --endpoints float64 --family "
                       f"{r.family} {r.target}")
    failures = 0
    case = _case(suite, "verdict", classname)
    if r.verdict != "conforms":
        m = r.counterexample
        failures += _fail(case, verdict_text(r), r.verdict,
                          "\n".join(counterexample_lines(m)) if m else verdict_text(r))
    for c in r.scope:
        case = _case(suite, _policy(r, c), classname)
        m = r.mismatches[c]
        if m is not None and r.policy == "auto" and len(r.scope) > 1:
            ET.SubElement(case, "skipped", message=f"does not follow {_policy(r, c)} "
                          "(auto: only the verdict fails)").text = "\n".join(
                              counterexample_lines(m))
        elif m is not None:
            failures += _fail(case, f"does not conform to {_policy(r, c)}", "nonconforming",
                              "\n".join(counterexample_lines(m)))
        elif not r.compared[c]:
            ET.SubElement(case, "skipped", message="no answer compared")
    case = _case(suite, "target answers every request", classname)
    if r.failed or r.unavailable:
        text = "\n".join(f"p {list(f.p)} q {list(f.q)}: {f.message}" for f in r.errors)
        failures += _fail(case, verdict_text(r), "target-failure", text or r.unavailable)
    case = _case(suite, "deterministic", classname)
    if r.nondeterministic is not None:
        found = r.nondeterministic
        failures += _fail(case, "an answer changed when asked again", "nondeterministic",
                          f"p {list(found.p)} q {list(found.q)}")
    elif not r.rechecked:
        ET.SubElement(case, "skipped", message="not checked")
    case = _case(suite, "coverage", classname)
    if r.uncovered():
        ET.SubElement(case, "skipped", message=f"{len(r.uncovered())} (group, class) cells "
                      "not covered")
    suite.set("tests", str(len(suite.findall("testcase"))))
    suite.set("failures", str(failures))
    suite.set("errors", "0")
    suite.set("skipped", str(len(suite.findall("testcase/skipped"))))
    suite.set("time", f"{r.seconds:.3f}")
    return suite


def document(r: RealResult) -> str:
    """The XML text of a ``<testsuites>`` holding the suite of ``r``."""
    root = ET.Element("testsuites", name="voxline check")
    root.append(suite_of(r))
    _legal(root)
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"
