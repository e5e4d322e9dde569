# A trajectory through Python equals the C++ env's bit for bit (env_trajectory.cpp writes it).
import os
import subprocess

import numpy as np
import pytest

import usv

WORLDS, SEED, STEPS = 32, 7, 300


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    exe = os.environ.get("USV_ENV_TRAJECTORY")
    if not exe:
        pytest.fail("USV_ENV_TRAJECTORY is not set (run the suite through ctest)")
    out = tmp_path_factory.mktemp("trajectory") / "phase2.bin"
    # the C++ side on 2 threads, Python's on 1: equal for any thread count
    subprocess.run([exe, "phase2", str(WORLDS), str(SEED), "2", str(STEPS), str(out)], check=True)
    return out.read_bytes()


class Reader:
    def __init__(self, data):
        self.data, self.at = data, 0

    def take(self, dtype, count):
        a = np.frombuffer(self.data, dtype=dtype, count=count, offset=self.at)
        self.at += a.nbytes
        return a


def test_python_trajectory_equals_the_cpp_env_bitwise(reference):
    r = Reader(reference)
    w, d, steps = r.take("<i4", 3)
    assert (w, steps) == (WORLDS, STEPS)
    env = usv.VectorEnv("phase2", WORLDS, seed=SEED, threads=1)
    assert d == env.obs_dim
    obs, _ = env.reset()
    assert obs.tobytes() == r.take("<f4", w * d).tobytes()
    ended = 0
    for t in range(steps):
        actions = r.take("<f4", w * 2).reshape(w, 2)
        obs, reward, terminated, truncated, info = env.step(actions)
        for name, got, dtype, n in (
            ("obs", obs, "<f4", w * d),
            ("final_obs", info["final_obs"], "<f4", w * d),
            ("reward", reward, "<f4", w),
            ("terminated", terminated.view(np.uint8), "u1", w),
            ("truncated", truncated.view(np.uint8), "u1", w),
            ("return", info["episode"]["r"], "<f4", w),
            ("length", info["episode"]["l"], "<i4", w),
            ("outcome", info["episode"]["outcome"], "u1", w),
        ):
            expected = r.take(dtype, n)
            assert np.ascontiguousarray(got).tobytes() == expected.tobytes(), (name, t)
        ended += int(info["_final_obs"].sum())
    assert env.state_hash() == int(r.take("<u8", 1)[0])
    assert r.at == len(reference)
    # the trajectory crossed autoresets and refused actions (every 7th step, one world)
    assert ended >= 20, ended
    assert int(env.invalid_actions.sum()) == len(range(3, STEPS, 7))
