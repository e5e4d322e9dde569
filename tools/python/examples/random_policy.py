#!/usr/bin/env python3
"""usv.VectorEnv under a uniformly random policy: outcomes and env-steps per second."""
import argparse
import time

import numpy as np

import usv


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--scenario", default="phase2")
    parser.add_argument("--worlds", type=int, default=4096)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()

    env = usv.VectorEnv(args.scenario, args.worlds, seed=args.seed, threads=args.threads)
    space = env.single_action_space  # (push, turn) in [0, 1] x [-1, 1]
    rng = np.random.default_rng(args.seed)
    actions = np.empty((env.num_envs, 2), np.float32)
    outcomes = np.zeros(len(usv.OUTCOMES), np.int64)
    obs, info = env.reset()
    start = time.perf_counter()
    for _ in range(args.steps):
        actions[:] = rng.uniform(space.low, space.high, actions.shape)
        obs, reward, terminated, truncated, info = env.step(actions)
        # same-step autoreset: obs already starts the next episode where info["_episode"]
        ended = info["_episode"]
        outcomes += np.bincount(info["episode"]["outcome"][ended], minlength=len(usv.OUTCOMES))
    seconds = time.perf_counter() - start
    print(f"{env.num_envs * args.steps / seconds:.3g} env-steps/s, episodes: "
          + ", ".join(f"{name} {n}" for name, n in zip(usv.OUTCOMES[1:], outcomes[1:])))


if __name__ == "__main__":
    main()
