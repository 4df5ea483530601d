#!/usr/bin/python3
"""validate_junit.py REPORT.xml: checks a JUnit XML report structurally, the
way CI systems read it: well-formed XML (the standard library's parser), a
<testsuites> root whose tests/failures attributes are the sums of its
suites', each <testsuite> with a name and tests/failures/errors/skipped
attributes equal to the counts of its <testcase> children (a case fails
with one <failure> child, each with a message), each <testcase> with a
classname and a name. Prints {"tests", "failures", "suites": [{"name",
"tests", "failures", "cases": [{"name", "failed", "text"}]}]} as JSON on
stdout. Exit 0 if valid, 1 with the reasons on stderr if not, 2 on usage or
I/O errors."""
import json
import sys
import xml.etree.ElementTree as ET


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        root = ET.parse(argv[1]).getroot()
    except ET.ParseError as e:
        print(f"validate_junit.py: not well-formed: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        print(f"validate_junit.py: {e}", file=sys.stderr)
        return 2
    problems = []
    if root.tag != "testsuites":
        problems.append(f"root element is <{root.tag}>, expected <testsuites>")
    out = {"tests": 0, "failures": 0, "suites": []}
    for suite in root:
        if suite.tag != "testsuite":
            problems.append(f"<{suite.tag}> under <testsuites>")
            continue
        name = suite.get("name")
        if not name:
            problems.append("a <testsuite> without a name")
        cases = []
        for case in suite:
            if case.tag != "testcase":
                continue
            if not case.get("name") or case.get("classname") is None:
                problems.append(f"{name}: a <testcase> without name or classname")
            failures = case.findall("failure")
            if len(failures) > 1:
                problems.append(f"{name}/{case.get('name')}: {len(failures)} <failure> elements")
            for f in failures:
                if not f.get("message"):
                    problems.append(f"{name}/{case.get('name')}: <failure> without a message")
            text = "".join((f.text or "") for f in failures) + "".join(
                (s.text or "") for s in case.findall("system-out"))
            cases.append({"name": case.get("name"), "failed": bool(failures), "text": text})
        tests, failed = len(cases), sum(c["failed"] for c in cases)
        for attr, want in (("tests", tests), ("failures", failed), ("errors", 0), ("skipped", 0)):
            if suite.get(attr) != str(want):
                problems.append(f"{name}: {attr}=\"{suite.get(attr)}\", counted {want}")
        out["suites"].append({"name": name, "tests": tests, "failures": failed, "cases": cases})
        out["tests"] += tests
        out["failures"] += failed
    for attr in ("tests", "failures"):
        if root.get(attr) != str(out[attr]):
            problems.append(f"<testsuites> {attr}=\"{root.get(attr)}\", counted {out[attr]}")
    if problems:
        for p in problems:
            print(f"validate_junit.py: {p}", file=sys.stderr)
        return 1
    json.dump(out, sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
