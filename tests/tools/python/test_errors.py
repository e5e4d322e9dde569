# Engine errors reach Python as usv.InputError (a ValueError) with the engine's message.
import pathlib

import pytest

import usv


def test_unknown_scenario_names_the_file():
    with pytest.raises(usv.InputError, match=r"no_such_scenario\.toml") as error:
        usv.VectorEnv("no_such_scenario", 4)
    assert isinstance(error.value, ValueError)


def test_bad_override_names_the_override_and_key():
    with pytest.raises(usv.InputError, match=r"lidar\.sectors") as error:
        usv.VectorEnv("phase2", 4, set=["lidar.sectors = 0"])
    assert str(error.value).startswith("--set 'lidar.sectors = 0'")
    with pytest.raises(usv.InputError, match=r"episode\.max_steps"):
        usv.describe("phase2", set=["episode.max_steps = -3"])


def test_bad_file_names_file_line_and_key(tmp_path, repo_root):
    text = (repo_root / "scenarios" / "phase2.toml").read_text()
    lines = text.splitlines()
    number = next(i for i, line in enumerate(lines) if line.startswith("sectors")) + 1
    lines[number - 1] = "sectors = -30"
    bad = tmp_path / "bad.toml"
    bad.write_text("\n".join(lines).replace('"vessels/', f'"{repo_root}/scenarios/vessels/') + "\n")
    with pytest.raises(usv.InputError) as error:
        usv.VectorEnv(str(bad), 4)
    message = str(error.value)
    assert str(bad) in message and f"{bad}:{number}:" in message and "sectors" in message, message


def test_unknown_key_is_refused(tmp_path, repo_root):
    text = (repo_root / "scenarios" / "phase2.toml").read_text()
    bad = tmp_path / "typo.toml"
    bad.write_text(
        text.replace('"vessels/', f'"{repo_root}/scenarios/vessels/')
        .replace("sectors = 30", "sectors = 30\nsector_count = 30")
    )
    with pytest.raises(usv.InputError, match="sector_count"):
        usv.VectorEnv(str(bad), 1)


def test_bad_sizes_are_value_errors():
    with pytest.raises(ValueError, match="num_worlds"):
        usv.VectorEnv("phase2", 0)
    with pytest.raises(ValueError, match="threads"):
        usv.VectorEnv("phase2", 4, 1, 0)


def test_bad_policy_file(tmp_path):
    missing = tmp_path / "missing.usvpol"
    with pytest.raises(usv.InputError, match=r"missing\.usvpol"):
        usv.Policy(str(missing))
    garbage = tmp_path / "garbage.usvpol"
    garbage.write_bytes(b"NOTAPOLICY" * 8)
    with pytest.raises(usv.InputError, match="magic"):
        usv.Policy(str(garbage))


def test_a_batch_the_machine_cannot_hold_is_refused_before_allocating():
    # 10**9 worlds of phase 2 take terabytes: refused with the estimate, never OOM-killed
    with pytest.raises(usv.InputError) as error:
        usv.VectorEnv("phase2", 10**9, 1, 1)
    message = str(error.value)
    assert message.startswith("env: num_worlds 1000000000: 1000000000 worlds of phase2"), message
    assert "need about" in message and "this process can still allocate" in message, message
    assert "fit" in message, message
