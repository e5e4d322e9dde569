#!/usr/bin/env python3
"""A minimal PPO-Clip on usv.VectorEnv with PyTorch (CleanRL's continuous-action recipe)."""
import argparse
import time

import numpy as np
import torch
from torch import nn

import usv


def mlp(inputs, outputs, hidden=64):
    return nn.Sequential(nn.Linear(inputs, hidden), nn.Tanh(), nn.Linear(hidden, hidden), nn.Tanh(),
                         nn.Linear(hidden, outputs))


class Agent(nn.Module):
    def __init__(self, obs_dim, action_dim):
        super().__init__()
        self.critic = mlp(obs_dim, 1)
        self.actor = mlp(obs_dim, action_dim)
        self.log_std = nn.Parameter(torch.full((action_dim,), -0.5))

    def value(self, obs):
        return self.critic(obs).squeeze(-1)

    def policy(self, obs):
        return torch.distributions.Normal(self.actor(obs), self.log_std.exp())


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--scenario", default="phase1")
    parser.add_argument("--worlds", type=int, default=64)
    parser.add_argument("--steps", type=int, default=128, help="rollout length per update")
    parser.add_argument("--updates", type=int, default=100)
    parser.add_argument("--threads", type=int, default=1, help="torch and env threads")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    gamma, lam, clip, epochs, minibatches = 0.99, 0.95, 0.2, 4, 4

    torch.manual_seed(args.seed)
    torch.set_num_threads(args.threads)
    env = usv.VectorEnv(args.scenario, args.worlds, seed=args.seed, threads=args.threads)
    n, d = env.num_envs, env.single_observation_space.shape[0]
    agent = Agent(d, env.single_action_space.shape[0])
    optimizer = torch.optim.Adam(agent.parameters(), lr=3e-4)
    obs_buf = torch.zeros(args.steps, n, d)
    act_buf = torch.zeros(args.steps, n, 2)
    logp_buf, rew_buf, done_buf, val_buf = (torch.zeros(args.steps, n) for _ in range(4))

    obs, _ = env.reset()
    next_obs = torch.tensor(obs)  # a copy: the env rewrites its buffer each step
    start = time.perf_counter()
    for update in range(1, args.updates + 1):
        returns, successes, episodes = [], 0, 0
        for t in range(args.steps):
            with torch.no_grad():
                dist = agent.policy(next_obs)
                a = dist.sample()
                obs_buf[t], act_buf[t] = next_obs, a
                logp_buf[t], val_buf[t] = dist.log_prob(a).sum(-1), agent.value(next_obs)
            # the policy acts in [-1, 1]^2; the env takes (push, turn) (usv/env_spec.hpp)
            env_action = usv.policy_to_env_action(a.clamp(-1, 1).numpy())
            obs, reward, terminated, truncated, info = env.step(env_action)
            reward = torch.tensor(reward)
            if truncated.any():  # bootstrap a cut episode from its last observation
                with torch.no_grad():
                    cut = torch.tensor(truncated)
                    final_value = agent.value(torch.tensor(info["final_obs"][truncated]))
                reward[cut] += gamma * final_value
            rew_buf[t], done_buf[t] = reward, torch.tensor(terminated | truncated).float()
            next_obs = torch.tensor(obs)
            ended = info["_episode"]
            returns += info["episode"]["r"][ended].tolist()
            successes += int((info["episode"]["outcome"][ended] == 1).sum())
            episodes += int(ended.sum())

        with torch.no_grad():  # generalised advantage estimation
            advantages = torch.zeros_like(rew_buf)
            last, next_value = torch.zeros(n), agent.value(next_obs)
            for t in reversed(range(args.steps)):
                live = 1.0 - done_buf[t]
                delta = rew_buf[t] + gamma * next_value * live - val_buf[t]
                last = delta + gamma * lam * live * last
                advantages[t], next_value = last, val_buf[t]
            targets = advantages + val_buf

        b_obs, b_act = obs_buf.reshape(-1, d), act_buf.reshape(-1, 2)
        b_logp, b_adv, b_ret = logp_buf.reshape(-1), advantages.reshape(-1), targets.reshape(-1)
        size = b_obs.shape[0]
        for _ in range(epochs):
            for idx in torch.randperm(size).chunk(minibatches):
                dist = agent.policy(b_obs[idx])
                ratio = (dist.log_prob(b_act[idx]).sum(-1) - b_logp[idx]).exp()
                adv = (b_adv[idx] - b_adv[idx].mean()) / (b_adv[idx].std() + 1e-8)
                actor_loss = -torch.min(ratio * adv, ratio.clamp(1 - clip, 1 + clip) * adv).mean()
                critic_loss = 0.5 * (agent.value(b_obs[idx]) - b_ret[idx]).pow(2).mean()
                loss = actor_loss + 0.5 * critic_loss
                optimizer.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(agent.parameters(), 0.5)
                optimizer.step()

        mean_return = np.mean(returns) if returns else float("nan")
        print(f"update {update}: {update * args.steps * n} steps, {episodes} episodes, "
              f"mean return {mean_return:.1f}, success {successes / max(episodes, 1):.0%}, "
              f"{update * args.steps * n / (time.perf_counter() - start):.0f} steps/s", flush=True)


if __name__ == "__main__":
    main()
