import json
import subprocess
import sys


def run(*args):
    return subprocess.run([sys.executable, "-m", "flightdyn", *args],
                          capture_output=True, text=True, timeout=60)


def test_lateral_mode_table_eq_5_93_to_5_99():
    r = run("modes", "b747", "--condition", "2", "--axis", "lateral")
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    dr = next(line for line in lines if line.startswith("dutch roll"))
    assert "-0.08067 +/- 0.7433i" in dr and "0.1079" in dr and "8.453" in dr
    assert "-1.23082" in next(line for line in lines if line.startswith("roll"))
    spiral = next(line for line in lines if line.startswith("spiral"))
    assert "-0.04641" in spiral and "14.935" in spiral


def test_json_output():
    r = run("modes", "b747", "--condition", "7", "--axis", "longitudinal", "--json")
    assert r.returncode == 0, r.stderr
    data = json.loads(r.stdout)
    assert [m["name"] for m in data] == ["short period", "phugoid", "phugoid"]
    assert any(m["t_double"] is not None for m in data)


def test_bad_aircraft_or_condition_is_one_line_and_exit_2():
    for args in (("modes", "b74", "--condition", "2"), ("modes", "b747", "--condition", "3")):
        r = run(*args)
        assert r.returncode == 2
        assert r.stdout == ""
        assert len(r.stderr.strip().splitlines()) == 1
        assert r.stderr.startswith("error: ")
