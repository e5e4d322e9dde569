# usv.Policy: a policy file's actor from Python, equal to the documented computation and, with
# usv.VectorEnv, to `usv eval`.
import json
import subprocess

import numpy as np
import pytest

import usv

OBS_DIM, HIDDEN = 94, 16


def write_policy(path, seed=0):
    rng = np.random.default_rng(seed)
    w1 = rng.normal(0, 0.3, (HIDDEN, OBS_DIM)).astype(np.float32)
    b1 = rng.normal(0, 0.1, HIDDEN).astype(np.float32)
    w2 = rng.normal(0, 0.3, (2, HIDDEN)).astype(np.float32)
    b2 = np.array([0.8, 0.0], np.float32)  # push ahead, so episodes end by goal or collision too
    mean = rng.normal(0, 0.1, OBS_DIM).astype(np.float32)
    inv_std = rng.uniform(0.5, 2.0, OBS_DIM).astype(np.float32)
    doc = {
        "format": "usv-policy", "version": 1, "obs_dim": OBS_DIM, "action_dim": 2,
        "scenario": "phase2", "observation_layout": "test",
        "normalizer": {"enabled": True, "clip": 5.0, "mean": mean.tolist(), "inv_std": inv_std.tolist()},
        "log_std": [-2.0, -2.0], "action_scale": [0.5, 1.0], "action_offset": [0.5, 0.0],
        "layers": [
            {"in": OBS_DIM, "out": HIDDEN, "activation": "relu", "weight": w1.tolist(), "bias": b1.tolist()},
            {"in": HIDDEN, "out": 2, "activation": "tanh", "weight": w2.tolist(), "bias": b2.tolist()},
        ],
    }
    path.write_text(json.dumps(doc))
    return w1, b1, w2, b2, mean, inv_std


@pytest.fixture
def policy_file(tmp_path):
    path = tmp_path / "p.json"
    return path, write_policy(path)


def observations(n, seed=1):
    env = usv.VectorEnv("phase2", n, seed=seed, threads=1)
    return env.reset()[0].copy()


def test_act_is_the_documented_computation(policy_file):
    path, (w1, b1, w2, b2, mean, inv_std) = policy_file
    policy = usv.Policy(str(path))
    assert (policy.obs_dim, policy.action_dim, policy.sizes) == (OBS_DIM, 2, [OBS_DIM, HIDDEN, 2])
    assert policy.parameter_count == HIDDEN * OBS_DIM + HIDDEN + 2 * HIDDEN + 2
    assert policy.scenario == "phase2" and policy.env_spec.obs_dim == OBS_DIM
    np.testing.assert_array_equal(policy.action_scale, [0.5, 1.0])
    obs = observations(40)
    x = np.clip((obs - mean) * inv_std, -5, 5)
    a = np.tanh(np.maximum(x @ w1.T + b1, 0) @ w2.T + b2)
    expected = a * np.array([0.5, 1.0], np.float32) + np.array([0.5, 0.0], np.float32)
    actions = policy.act(obs)
    assert actions.shape == (40, 2) and actions.dtype == np.float32
    np.testing.assert_allclose(actions, expected, atol=2e-6)
    # one observation, or any batch: the same bits (Policy::act's fixed order)
    assert policy.act(obs[7]).tobytes() == actions[7].tobytes()
    assert policy.act(obs[:17]).tobytes() == actions[:17].tobytes()
    out = np.empty((40, 2), np.float32)
    assert policy.act(obs, out=out) is out and out.tobytes() == actions.tobytes()
    with pytest.raises(ValueError, match=r"\(n, 94\)"):
        policy.act(obs[:, :90])
    with pytest.raises(ValueError, match="out"):
        policy.act(obs, out=np.empty((40, 2), np.float64))


def test_sampled_actions_are_seeded_gaussians(policy_file):
    path, _ = policy_file
    policy = usv.Policy(str(path))
    obs = np.repeat(observations(1), 4000, axis=0)
    mean = policy.act(obs[:1], deterministic=True)[0]
    first = policy.act(obs, deterministic=False, seed=3)
    second = policy.act(obs, deterministic=False)  # the next draw of the same sequence
    assert not np.array_equal(first, second)
    assert policy.act(obs, deterministic=False, seed=3).tobytes() == first.tobytes()
    assert (first[:, 0] >= 0).all() and (first[:, 0] <= 1).all()
    assert (np.abs(first[:, 1]) <= 1).all()
    # env std = action_scale * exp(log_std); the turn is far enough from its bounds not to clip
    assert abs(mean[1]) < 0.5
    assert abs(np.median(first[:, 1]) - mean[1]) < 0.01
    assert np.std(first[:, 1]) == pytest.approx(np.exp(-2.0), rel=0.05)


def test_policy_for_another_observation_size_is_refused(policy_file):
    path, _ = policy_file
    assert usv.Policy(str(path), scenario="phase2").env_spec.obs_dim == OBS_DIM
    # a one-ring scenario observes 4 + 30 values
    with pytest.raises(usv.InputError, match=r"94 values.* 34"):
        usv.Policy(str(path), scenario=str(single_ring_scenario(path.parent)))


def test_a_file_without_a_contract_brings_no_lidar(policy_file):
    # version 1 carries no observation contract: the env is the scenario's as written
    path, _ = policy_file
    assert usv.Policy(str(path), scenario="phase2").lidar_overrides == []


def single_ring_scenario(folder):
    from conftest import ROOT

    text = (ROOT / "scenarios" / "phase2.toml").read_text()
    text = text.replace('"vessels/', f'"{ROOT}/scenarios/vessels/').replace(
        "rings_deg = [1, -7, -15]", "rings_deg = [1]"
    )
    path = folder / "one_ring.toml"
    path.write_text(text)
    return path


def test_policy_through_the_vector_env_equals_usv_eval(policy_file, binary_dir):
    path, _ = policy_file
    episodes, seed = 24, 3
    result = subprocess.run(
        [str(binary_dir / "usv"), "eval", "--scenario", "phase2", "--policy", str(path),
         "--episodes", str(episodes), "--seed", str(seed), "--json"],
        check=True, capture_output=True, text=True,
    )
    expected = json.loads(result.stdout)
    policy = usv.Policy(str(path))
    env = usv.VectorEnv("phase2", episodes, seed=seed, threads=2)
    obs, _ = env.reset()
    outcome = np.zeros(episodes, np.uint8)
    returns = np.zeros(episodes, np.float64)
    lengths = np.zeros(episodes, np.int64)
    while (outcome == 0).any():
        obs, _, _, _, info = env.step(policy.act(obs))
        first = info["_episode"] & (outcome == 0)
        outcome[first] = info["episode"]["outcome"][first]
        returns[first] = info["episode"]["r"][first]
        lengths[first] = info["episode"]["l"][first]
    counts = {name: int((outcome == k).sum()) for k, name in enumerate(usv.OUTCOMES)}
    assert counts["success"] + counts["collision"] >= 2, counts  # not all lost
    for name in ("success", "collision", "lost"):
        assert counts[name] == expected[name], (name, counts, expected)
    assert returns.mean() == pytest.approx(expected["mean_return"], rel=1e-9)
    assert lengths.mean() == pytest.approx(expected["mean_steps"], rel=1e-12)
