#!/usr/bin/env python3
"""Throughput of usv.VectorEnv stepped from Python against the same env stepped from C++.

Both loops step one env object through the same eight seeded action sets (as `usv bench env`
does) and count ended episodes, as a learner reads them. Each repeat alternates between the two
in chunks of a few steps, so that load from other processes on a shared machine falls on both
alike. docs/benchmarks.md#python-module-throughput.

  PYTHONPATH=build/python python3 tools/python/bench_vector_env.py [--worlds 4096 --threads 2]
"""
import argparse
import json
import os
import platform
import statistics
import subprocess
import time

import numpy as np

import usv


def machine():
    model = platform.processor() or "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            model = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return f"{model}, {os.cpu_count()} logical CPUs"


def action_sets(worlds, seed, count=8):
    rng = np.random.default_rng(seed)
    push = rng.uniform(0.3, 1.0, (count, worlds))
    turn = rng.uniform(-1.0, 1.0, (count, worlds))
    return np.ascontiguousarray(np.stack([push, turn], axis=2), dtype=np.float32)


def python_loop(env, sets, steps):
    episodes = 0
    start = time.perf_counter()
    for i in range(steps):
        obs, reward, terminated, truncated, info = env.step(sets[i % len(sets)])
        episodes += np.count_nonzero(info["_episode"])
    return time.perf_counter() - start, episodes


def random_policy_loop(env, steps, rng):
    # a policy drawn in Python each step (numpy's generator allocates the new actions)
    low, high = env.single_action_space.low, env.single_action_space.high
    start = time.perf_counter()
    for _ in range(steps):
        actions = rng.uniform(low, high, (env.num_envs, 2)).astype(np.float32)
        env.step(actions)
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--scenario", default="phase2")
    parser.add_argument("--worlds", type=int, default=4096)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--steps", type=int, default=200, help="steps per repeat and loop")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--chunk", type=int, default=10, help="steps per turn of each loop")
    parser.add_argument("--usv", help="also run `USV bench env --json` (another process) for reference")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()

    env = usv.VectorEnv(args.scenario, args.worlds, seed=2025, threads=args.threads)
    env.reset()
    sets = action_sets(args.worlds, 2025)
    env._cpp_step_loop(sets, 5)  # warm-up
    python_loop(env, sets, 5)
    cpp, py, ratios = [], [], []
    for _ in range(args.repeats):
        c_seconds = p_seconds = 0.0
        for first in range(0, args.steps, args.chunk):
            n = min(args.chunk, args.steps - first)
            c_seconds += env._cpp_step_loop(sets, n)[0]
            p_seconds += python_loop(env, sets, n)[0]
        cpp.append(args.worlds * args.steps / c_seconds)
        py.append(args.worlds * args.steps / p_seconds)
        ratios.append(c_seconds / p_seconds)
    rng = np.random.default_rng(7)
    random_rate = args.worlds * args.steps / random_policy_loop(env, args.steps, rng)
    result = {
        "scenario": env.scenario_path,
        "worlds": args.worlds,
        "threads": args.threads,
        "steps": args.steps,
        "repeats": args.repeats,
        "chunk": args.chunk,
        "cpp_steps_per_s": statistics.median(cpp),
        "python_steps_per_s": statistics.median(py),
        "python_over_cpp": statistics.median(ratios),
        "python_random_policy_steps_per_s": random_rate,
        "machine": machine(),
    }
    if args.usv:
        out = subprocess.run(
            [args.usv, "bench", "env", "--scenario", args.scenario, "--worlds", str(args.worlds),
             "--threads", str(args.threads), "--steps", str(args.steps), "--json"],
            check=True, capture_output=True, text=True,
        ).stdout
        result["usv_bench_env_steps_per_s"] = json.loads(out)["steps_per_s"]
    if args.json:
        print(json.dumps(result))
        return
    print(result["machine"])
    print(f"{result['scenario']}: {args.worlds} worlds, {args.threads} threads, "
          f"{args.steps} steps x {args.repeats} repeats, alternating every {args.chunk} steps (medians)")
    print(f"C++ loop:    {result['cpp_steps_per_s']:.4g} env-steps/s")
    print(f"Python loop: {result['python_steps_per_s']:.4g} env-steps/s "
          f"({100 * result['python_over_cpp']:.1f} % of C++)")
    print(f"Python, numpy random policy each step: {random_rate:.4g} env-steps/s")
    if args.usv:
        print(f"usv bench env (own process): {result['usv_bench_env_steps_per_s']:.4g} env-steps/s")


if __name__ == "__main__":
    main()
