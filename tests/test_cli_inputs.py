"""Every subcommand with a bad value of each of its options ends in exit
status 2 and a one-line message that names the option (or the file and
field) and the value, never a traceback and never after a long computation
(issue 12). Also: every subcommand's ``--help`` prints.

The cases run in this process through :func:`rotorlag.cli.main`; the
slowest (``release --step 1``, rejected after the trim) takes about 2 s.
"""
import pytest

from rotorlag.cli import build_parser, main

SUBCOMMANDS = ["blade", "campbell", "trim", "hysteresis", "backbone",
               "release", "calibrate", "study", "resonance",
               "equivalent"]


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("bad")
    (d / "binary.toml").write_bytes(b"\xff\xfe\x00binary")
    (d / "nostruct.toml").write_text('name = "x"\nstructure = "s.csv"\n')
    (d / "nan.csv").write_text("curve,angle_rad,moment_nm\n0,0.0,0\n"
                               "0,nan,1\n0,0.01,2\n")
    (d / "force.csv").write_text("curve,displacement_m,force_n\n0,0.0,0\n"
                                 "0,0.001,10\n0,0.002,20\n")
    (d / "afile").write_text("x")
    zero = ["curve,angle_rad,moment_nm"]
    for curve in ("frictionless", "loop"):
        zero += [f"{curve},{a},0" for a in (0.0, 0.005, 0.01, -0.01, 0.0)]
    (d / "zero.csv").write_text("\n".join(zero) + "\n")
    (d / "typo.dat").write_text("a section file\n2  n_secs:\n")
    (d / "typo.toml").write_text('[config.Mod]\nroot = "joint"\n'
                                 'fricton = false\n')
    return d


# (arguments, words the message must hold); {d} is the fixture directory.
# /proc/nope stands for an unwritable place (the tests may run as root).
CASES = [
    ("blade --blade {d}/binary.toml", ["binary.toml", "UTF-8"]),
    ("blade --blade {d}/missing.toml", ["missing.toml", "cannot read"]),
    ("blade --blade {d}/nostruct.toml", ["nostruct.toml", "'structure'",
                                        "s.csv"]),
    ("blade --blade {d}/typo.dat", ["typo.dat", "BModes section property "
                                    "file", "--blade DECK.bmi"]),
    ("blade --elements 0", ["--elements 0"]),
    ("blade --elements 1000", ["--elements 1000", "200"]),
    ("blade --plot {d}/x.xyz", ["--plot", "x.xyz", "figure format"]),
    ("blade --plot /proc/nope/x.png", ["--plot", "/proc/nope"]),
    ("blade --export-bmodes {d}/afile", ["--export-bmodes", "not a "
                                                            "directory"]),
    ("campbell --omega abc", ["--omega", "abc"]),
    ("campbell --omega -10,20", ["--omega", "-10"]),
    ("campbell --omega 0:50:0", ["--omega", "0:50:0"]),
    ("campbell --omega nan", ["--omega", "nan", "finite"]),
    ("campbell --omega 0:inf:3", ["--omega", "0:inf:3", "finite"]),
    ("campbell --omega 0:50:2.5", ["--omega", "0:50:2.5", "START:STOP:COUNT",
                                   "whole number"]),
    ("campbell --collective 95", ["--collective 95"]),
    ("campbell --collective nan", ["--collective nan"]),
    ("campbell --modes 0", ["--modes 0"]),
    ("campbell --elements -3", ["--elements -3"]),
    ("campbell --config Nope", ["--config", "Nope", "have: Lin"]),
    ("campbell --configs {d}/missing.toml", ["missing.toml"]),
    ("campbell --configs {d}/binary.toml", ["binary.toml", "UTF-8"]),
    ("campbell --configs {d}/typo.toml", ["typo.toml", "config.Mod",
                                          "'fricton'", "known: root"]),
    ("campbell --table /proc/nope/x.csv", ["--table", "/proc/nope"]),
    ("campbell --shapes {d}/x.xyz", ["--shapes", "figure format"]),
    ("campbell --shapes-table /proc/nope/x.json", ["--shapes-table"]),
    ("trim --collective nan", ["--collective nan"]),
    ("trim --collective 8 --density -1", ["--density -1"]),
    ("trim --collective 8 --density 50", ["--density 50"]),
    ("trim --collective 8 --config Nope", ["--config", "Nope"]),
    ("trim --collective 8 --elements 0", ["--elements 0"]),
    ("trim --collective 8 --plot {d}/x.xyz", ["--plot", "figure format"]),
    ("hysteresis --axial-force -1000", ["--axial-force -1000"]),
    ("hysteresis --steps 0", ["--steps 0", "at least 8"]),
    ("hysteresis --steps 1", ["--steps 1"]),
    ("hysteresis --radius 10", ["--radius 10"]),
    ("hysteresis --amplitudes abc", ["--amplitudes", "abc"]),
    ("hysteresis --amplitudes -100", ["--amplitudes -100"]),
    ("hysteresis --amplitudes 0", ["--amplitudes 0"]),
    ("hysteresis --amplitudes 1e6", ["--amplitudes 1e+06",
                                     "no static equilibrium"]),
    ("hysteresis --collective 95", ["--collective 95"]),
    ("hysteresis --plot {d}/x.xyz", ["--plot"]),
    ("backbone --collective 95", ["--collective 95"]),
    ("backbone --collective 10 --amplitudes abc", ["--amplitudes", "abc"]),
    ("backbone --collective 10 --amplitudes -0.1", ["--amplitudes -0.1"]),
    ("backbone --collective 10 --amplitudes 0.01,5", ["--amplitudes 5",
                                                      "0.49"]),
    ("backbone --collective 10 --amplitudes 0:0.1:0", ["--amplitudes"]),
    ("backbone --collective 10 --amplitudes 0.01:0.1:0.01",
     ["--amplitudes", "START:STOP:COUNT", "0.01"]),
    ("backbone --collective 10 --release 0", ["--release 0"]),
    ("backbone --collective 10 --release abc", ["--release", "abc"]),
    ("backbone --collective 10 --config Nope", ["--config", "Nope"]),
    ("backbone --collective 10 --plot {d}/x.xyz", ["--plot",
                                                   "figure format"]),
    ("backbone --collective 10 --elements 0", ["--elements 0"]),
    ("release --collective 10 --force 0", ["--force 0"]),
    ("release --collective 10 --force inf", ["--force inf"]),
    ("release --collective 10 --force nan", ["--force nan"]),
    ("release --collective 10 --force 1e9", ["--force 1e+09",
                                             "no static equilibrium"]),
    ("release --collective 10 --force 150 --step -0.001", ["--step -0.001"]),
    ("release --collective 10 --force 150 --step 1", ["--step 1",
                                                      "steps a period"]),
    ("release --collective 10 --force 150 --step 1e-6", ["--step 1e-06",
                                                         "steps a period",
                                                         "at most 2000"]),
    ("release --collective 10 --force 150 --periods 0", ["--periods 0"]),
    ("release --collective 10 --force 150 --periods 1000",
     ["--periods 1000", "at most"]),
    ("release --collective 10 --force 150 --decay-periods -1",
     ["--decay-periods -1"]),
    ("release --collective 10 --force 150 --decay-periods 1000",
     ["--decay-periods 1000"]),
    ("release --collective 95 --force 150", ["--collective 95"]),
    ("release --collective 10 --force 150 --config Nope", ["--config"]),
    ("release --collective 10 --force 150 --save {d}/afile", ["--save"]),
    ("release --collective 10 --force 150 --animate {d}/x.avi",
     ["--animate", "movie format"]),
    ("release --collective 10 --force 150 --animate /proc/nope/x.gif",
     ["--animate"]),
    ("release --collective 10 --force 150 --exudyn-solution "
     "/proc/nope/x.txt", ["--exudyn-solution"]),
    ("release --collective 10 --force 150 --elements 500",
     ["--elements 500"]),
    ("calibrate {d}/nan.csv", ["nan.csv", "line 3", "nan"]),
    ("calibrate {d}/missing.csv", ["missing.csv"]),
    ("calibrate {d}/binary.toml", ["binary.toml", "UTF-8"]),
    ("calibrate {d}/force.csv --lever -1", ["--lever -1"]),
    ("calibrate {d}/force.csv", ["--lever"]),
    ("calibrate {d}/zero.csv", ["zero.csv", "frictionless",
                                "'moment_nm' is 0 in all 5 rows"]),
    ("calibrate {d}/nan.csv --lever 0.04", ["--lever 0.04", "angle_rad",
                                            "displacement_m"]),
    ("calibrate {d}/nan.csv --friction-lever 0.04", ["--friction-lever",
                                                     "--axial-force"]),
    ("calibrate {d}/nan.csv --sliders 0", ["--sliders 0"]),
    ("calibrate {d}/nan.csv --sliders 50", ["--sliders 50", "at most 10",
                                            "cost"]),
    ("calibrate {d}/nan.csv --axial-force -5", ["--axial-force"]),
    ("calibrate {d}/nan.csv --toml /proc/nope/x.toml", ["--toml"]),
    ("calibrate {d}/nan.csv --plot {d}/x.xyz", ["--plot"]),
    ("study --out {d}/afile", ["--out", "not a directory"]),
    ("study --out /proc/nope", ["--out", "/proc"]),
    ("study --scheduler notaurl", ["--scheduler notaurl"]),
    ("study --collective abc", ["--collective", "abc"]),
    ("study --collective 20:8:1", ["--collective", "20:8:1"]),
    ("study --collective 8:20:13", ["--collective", "8:20:13",
                                    "START:STOP:STEP", "8:20:1"]),
    ("study --amplitudes 0.01,0.1", ["--amplitudes", "--backbone"]),
    ("study --force 0", ["--force 0"]),
    ("study --force inf", ["--force", "inf"]),
    ("study --config Nope", ["--config Nope"]),
    ("study --configs {d}/missing.toml", ["missing.toml"]),
    ("study --workers 0", ["--workers 0"]),
    ("study --steps-per-period 2", ["--steps-per-period 2"]),
    ("study --steps-per-period 100000", ["--steps-per-period 100000",
                                         "3e+05 time steps", "at most 2000"]),
    ("study --periods 0", ["--periods 0"]),
    ("study --periods 1000", ["--periods 1000"]),
    ("study --elements 0", ["--elements 0"]),
    ("study --elements 1000", ["--elements 1000"]),
    ("study --decay-periods 0", ["--decay-periods 0"]),
    ("study --backbone-only --amplitudes abc", ["--amplitudes", "abc"]),
    ("study --backbone --amplitudes 0,1", ["--amplitudes 0", "0.491"]),
    ("study --blade {d}/binary.toml", ["binary.toml"]),
]


@pytest.mark.parametrize("arguments, words", CASES,
                         ids=[c[0].replace("{d}/", "") for c in CASES])
def test_bad_value_is_exit_2_naming_it(arguments, words, files, capsys,
                                       monkeypatch):
    monkeypatch.chdir(files)                 # a study would write here
    argv = arguments.format(d=files).split()
    assert main(argv) == 2
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("rotorlag: error: "), err
    for word in words:
        assert word.format(d=files) in err, (word, err)
    assert not (files / "study").exists()    # refused before running


@pytest.mark.parametrize("arguments", ["release --elements x",
                                       "study --workers two",
                                       "campbell --modes 1.5"])
def test_a_value_of_the_wrong_type_is_argparse_exit_2(arguments, capsys):
    with pytest.raises(SystemExit) as done:
        main(arguments.split())
    assert done.value.code == 2
    assert arguments.split()[1] in capsys.readouterr().err


@pytest.mark.parametrize("command", SUBCOMMANDS)
def test_every_subcommand_prints_its_help(command, capsys):
    with pytest.raises(SystemExit) as done:
        main([command, "--help"])
    assert done.value.code == 0
    assert f"usage: rotorlag {command}" in capsys.readouterr().out


def test_the_subcommand_list_is_complete():
    usage = build_parser().format_usage()
    listed = usage[usage.index("{") + 1:usage.index("}")].split(",")
    assert sorted(listed) == sorted(SUBCOMMANDS)


def test_view_without_a_display_is_refused(monkeypatch, capsys):
    # Exudyn's renderer needs a display: refused before computing
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert main(["release", "--collective", "10", "--force", "150",
                 "--view"]) == 2
    assert "--view: no display" in capsys.readouterr().err


@pytest.mark.parametrize("command, option, words", [
    ("campbell", "--omega", ["START:STOP:COUNT", "COUNT values"]),
    ("backbone", "--amplitudes", ["START:STOP:COUNT", "COUNT values"]),
    ("study", "--amplitudes", ["START:STOP:COUNT", "COUNT values"]),
    ("study", "--collective", ["START:STOP:STEP", "STEP apart"])])
def test_range_options_say_their_convention(command, option, words):
    # --collective takes a step, --omega and --amplitudes a count: each
    # option's help says which
    parser = build_parser()
    sub = parser._subparsers._group_actions[0].choices[command]
    action = next(a for a in sub._actions if option in a.option_strings)
    text = f"{action.metavar} {action.help}"
    for word in words:
        assert word in text, (word, text)


def _stop_before_running(monkeypatch):
    # the warnings come before the study directory is opened; stop there
    import rotorlag.study.runner as runner

    def interrupt(*args, **kwargs):
        raise KeyboardInterrupt
    monkeypatch.setattr(runner, "open_directory", interrupt)


def test_a_large_grid_is_warned_before_starting(tmp_path, monkeypatch,
                                                capsys):
    _stop_before_running(monkeypatch)
    assert main(["study", "--config", "Lin", "--collective", "8:20:0.001",
                 "--force", "150", "--out", str(tmp_path / "s"),
                 "--no-report"]) == 130
    err = capsys.readouterr().err
    assert "rotorlag: warning: " in err and "12001 points" in err, err


def test_more_workers_than_cpus_is_warned(tmp_path, monkeypatch, capsys):
    import os
    _stop_before_running(monkeypatch)
    workers = (os.cpu_count() or 1) + 1
    assert main(["study", "--quick", "--workers", str(workers), "--out",
                 str(tmp_path / "s"), "--no-report"]) == 130
    err = capsys.readouterr().err
    assert "rotorlag: warning: " in err and f"workers = {workers}" in err \
        and f"{os.cpu_count()} CPUs" in err, err
    # within the CPU count: no warning
    assert main(["study", "--quick", "--workers", "1", "--out",
                 str(tmp_path / "s"), "--no-report"]) == 130
    assert "warning" not in capsys.readouterr().err
