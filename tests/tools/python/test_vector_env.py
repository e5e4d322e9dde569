# usv.VectorEnv: Gymnasium vector-env semantics, spaces and spec, autoreset, zero-copy views.
import gc
import math
import threading
import tracemalloc

import numpy as np
import pytest

import usv


def random_actions(rng, n):
    return np.stack([rng.uniform(0.2, 1.0, n), rng.uniform(-1.0, 1.0, n)], axis=1).astype(np.float32)


def test_spaces_and_spec_come_from_the_engine():
    env = usv.VectorEnv("phase2", 4, seed=1, threads=1)
    spec = env.env_spec
    assert spec.obs_dim == 94 and spec.num_rings == 3 and spec.sectors == 30
    assert env.single_observation_space.shape == (94,)
    assert env.single_observation_space.dtype == np.float32
    assert env.observation_space.shape == (4, 94)
    assert env.single_action_space.shape == (2,)
    np.testing.assert_array_equal(env.single_action_space.low, [0.0, -1.0])
    np.testing.assert_array_equal(env.single_action_space.high, [1.0, 1.0])
    assert env.action_space.shape == (4, 2) and env.num_envs == 4
    names = spec.observation_names
    assert len(names) == 94
    assert names[:4] == ["goal_distance", "goal_bearing", "surge", "yaw_rate"]
    assert names[4] == "lidar_ring0[0]" and names[-1] == "lidar_ring2[29]"
    fields = {f.name: f for f in spec.observation}
    assert fields["surge"].unit == "m/s"
    assert fields["surge"].scale == pytest.approx(1.0 / spec.top_speed, rel=1e-6)
    assert fields["lidar_ring1"].offset == 34 and fields["lidar_ring1"].count == 30
    assert spec.observation_scale[5] == pytest.approx(1.0 / spec.max_range, rel=1e-6)
    assert spec.action_period == pytest.approx(0.1)
    assert usv.describe("phase2").obs_dim == 94
    assert usv.describe("phase2", set=["lidar.rings_deg = [1]"]).obs_dim == 34
    obs, info = env.reset()
    assert info == {}
    assert env.single_observation_space.contains(obs[0])
    np.testing.assert_array_equal(
        usv.policy_to_env_action(np.array([[-1, -1], [1, 0.5]], np.float32)), [[0, -1], [1, 0.5]]
    )


def test_step_returns_the_same_read_only_views_every_step():
    env = usv.VectorEnv("phase2", 8, seed=3, threads=1)
    obs0, _ = env.reset()
    rng = np.random.default_rng(0)
    first = env.step(random_actions(rng, 8))
    pointers = [a.__array_interface__["data"][0] for a in first[:4]]
    for _ in range(5):
        again = env.step(random_actions(rng, 8))
        for a, b in zip(first[:4], again[:4]):
            assert a is b
        assert [a.__array_interface__["data"][0] for a in again[:4]] == pointers
        for key in ("final_obs", "_final_obs", "episode", "_episode"):
            assert again[4][key] is first[4][key]
    obs, reward, terminated, truncated, info = first
    assert obs is obs0 and obs.dtype == np.float32 and obs.shape == (8, 94)
    assert reward.dtype == np.float32 and terminated.dtype == np.bool_ and truncated.dtype == np.bool_
    for array in (obs, reward, terminated, truncated, info["final_obs"], info["episode"]):
        assert not array.flags.writeable
        with pytest.raises(ValueError):
            array[0] = 0


def test_no_array_is_allocated_per_step():
    env = usv.VectorEnv("phase2", 64, seed=3, threads=1)
    env.reset()
    actions = random_actions(np.random.default_rng(1), 64)
    env.step(actions)
    tracemalloc.start()
    try:
        start, _ = tracemalloc.get_traced_memory()
        tracemalloc.reset_peak()
        for _ in range(50):
            obs, reward, terminated, truncated, info = env.step(actions)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    # one copied observation array would be 64 x 94 x 4 = 24 KB; the tuples and dict are < 2 KB
    assert peak - start < 4096, peak - start


def test_views_keep_the_engine_alive():
    env = usv.VectorEnv("phase2", 4, seed=3, threads=1)
    obs, _ = env.reset()
    kept = obs.copy()
    del env
    gc.collect()
    np.testing.assert_array_equal(obs, kept)


def test_same_step_autoreset_with_final_obs_and_episode_records():
    limit = 5
    a = usv.VectorEnv("phase2", 16, seed=11, threads=1, set=[f"episode.max_steps = {limit}"])
    b = usv.VectorEnv("phase2", 16, seed=11, threads=1, set=[f"episode.max_steps = {limit + 1}"])
    a.reset(), b.reset()
    rng = np.random.default_rng(5)
    returns = np.zeros(16, np.float32)
    ended_early = np.zeros(16, bool)
    for t in range(limit):
        actions = random_actions(rng, 16)
        obs, reward, terminated, truncated, info = a.step(actions)
        b_obs = b.step(actions)[0]
        returns += reward
        if t < limit - 1:
            ended_early |= info["_final_obs"]
            np.testing.assert_array_equal(info["_final_obs"], terminated | truncated)
    assert not truncated[ended_early].any()
    live = ~ended_early & ~terminated
    assert live.sum() >= 8, "random actions ended too many episodes early"
    assert truncated[live].all() and info["_final_obs"][live].all()
    # final_obs: the observation the world would have shown without the reset
    np.testing.assert_array_equal(info["final_obs"][live], b_obs[live])
    # obs: the first observation of the next episode, as a plain reset shows it
    np.testing.assert_array_equal(obs[live], b.reset()[0][live])
    assert not np.array_equal(obs[live], info["final_obs"][live])
    episode = info["episode"]
    assert episode.dtype == usv.EPISODE_DTYPE
    np.testing.assert_array_equal(episode["l"][live], limit)
    np.testing.assert_allclose(episode["r"][live], returns[live], rtol=1e-5, atol=1e-5)
    assert (episode["outcome"][live] == usv.OUTCOMES.index("lost")).all()
    np.testing.assert_allclose(episode["terms"][live].sum(axis=1), episode["r"][live], atol=1e-4)
    assert episode["terms"].shape == (16, len(usv.REWARD_TERMS))


def test_nan_action_ends_its_world_as_diverged_and_leaves_the_others():
    env = usv.VectorEnv("phase2", 4, seed=2, threads=1)
    ref = usv.VectorEnv("phase2", 4, seed=2, threads=1)
    env.reset(), ref.reset()
    actions = np.tile(np.array([0.8, 0.3], np.float32), (4, 1))
    env.step(actions), ref.step(actions)
    bad = actions.copy()
    bad[1, 0] = np.nan
    obs, reward, terminated, truncated, info = env.step(bad)
    ref_obs = ref.step(actions)[0]
    np.testing.assert_array_equal(env.invalid_actions, [0, 1, 0, 0])
    # world 1's episode ends as diverged (docs/environment.md#divergence) and restarts
    assert terminated[1] and reward[1] == 0.0
    assert info["episode"]["outcome"][1] == usv.OUTCOMES.index("diverged")
    assert np.isfinite(obs).all() and np.isfinite(info["final_obs"][1]).all()
    others = [0, 2, 3]
    np.testing.assert_array_equal(obs[others], ref_obs[others])


def test_actions_are_converted_and_their_shape_checked():
    env = usv.VectorEnv("phase2", 4, seed=2, threads=1)
    ref = usv.VectorEnv("phase2", 4, seed=2, threads=1)
    env.reset(), ref.reset()
    actions = random_actions(np.random.default_rng(3), 4)
    env.step(actions.astype(np.float64))  # converted to float32 (exactly: float32 values)
    ref.step(actions.tolist())
    assert env.state_hash() == ref.state_hash()
    with pytest.raises(ValueError, match=r"shape \(4, 2\).*got \(3, 2\)"):
        env.step(np.zeros((3, 2), np.float32))
    with pytest.raises(ValueError, match=r"got \(8,\)"):
        env.step(np.zeros(8, np.float32))
    with pytest.raises((TypeError, ValueError)):
        env.step("fast")


def test_reset_seed_rebuilds_reproducibly():
    env = usv.VectorEnv("phase2", 4, seed=5, threads=1)
    first, _ = env.reset()
    first = first.copy()
    env.step(np.full((4, 2), 0.5, np.float32))
    again, _ = env.reset()
    assert not np.array_equal(again, first)  # new episodes
    old_view = again
    reseeded, _ = env.reset(seed=5)
    np.testing.assert_array_equal(reseeded, first)
    assert reseeded is not old_view and env.seed == 5
    other, _ = env.reset(seed=6)
    assert not np.array_equal(other, first) and env.seed == 6
    assert usv.VectorEnv("phase2", 4, seed=6, threads=1).reset()[0].tobytes() == other.tobytes()


def test_any_thread_count_gives_the_same_bits():
    envs = [usv.VectorEnv("phase2", 40, seed=9, threads=t) for t in (1, 2)]
    for e in envs:
        e.reset()
    rng = np.random.default_rng(9)
    for _ in range(30):
        actions = random_actions(rng, 40)
        outs = [e.step(actions) for e in envs]
        assert outs[0][0].tobytes() == outs[1][0].tobytes()
        assert outs[0][1].tobytes() == outs[1][1].tobytes()
    assert envs[0].state_hash() == envs[1].state_hash()


def test_the_gil_is_released_during_a_step():
    # One thread can only find another's step in progress if that one released the GIL in it.
    env = usv.VectorEnv("phase2", 2048, seed=1, threads=1)
    env.reset()
    actions = random_actions(np.random.default_rng(2), 2048)
    stop = threading.Event()
    refused = []

    def stepper():
        while not stop.is_set():
            try:
                env.step(actions)
            except RuntimeError as error:
                refused.append(str(error))
                stop.set()

    workers = [threading.Thread(target=stepper) for _ in range(2)]
    for w in workers:
        w.start()
    stop.wait(timeout=60)
    stop.set()
    for w in workers:
        w.join()
    assert refused and "another thread" in refused[0]


def test_close_refuses_further_steps():
    with usv.VectorEnv("phase2", 2, seed=1) as env:
        env.reset()
    with pytest.raises(RuntimeError, match="closed"):
        env.step(np.zeros((2, 2), np.float32))
    assert env.metadata["autoreset_mode"] == "same-step"
    assert "phase2" in repr(env)


def test_the_issue_command_runs_at_4096_worlds():
    e = usv.VectorEnv("phase2", 4096, 1, 2)
    e.reset()
    obs, reward, terminated, truncated, info = e.step(np.tile([0.8, 0.0], (4096, 1)))
    assert obs.shape == (4096, 94) and np.isfinite(obs).all() and np.isfinite(reward).all()
    assert math.isfinite(float(reward.sum()))
