"""PPO on tpsim/Crossroad-v0 with and without the prediction features, same seeds.

Trains Stable-Baselines3's PPO twice on ``gymnasium.make_vec(..., vectorization_mode="async")``
(one SUMO process per env): once seeing the K nearest road users *and* their CV-predicted
futures (``pred_xy``, ``pred_sigma``), once with the predictions filtered out of the observation.
Both runs use the same env seeds and the same PPO seed. Writes a learning-curve plot and
evaluates both policies with ``tpsim plan-eval``'s metrics (``tpsim.planning.summary``).

Two choices make the comparison meaningful. The collision penalty is raised from the env's 10 to
100 (``--collision-penalty``): with 10, a crash costs less than the progress reward of waiting for a
gap, so PPO's best policy drives through whatever it sees and predictions cannot help it.
Observations and rewards are normalised by SB3's ``VecNormalize`` (positions in metres and
speeds in m/s span very different ranges); the policy is evaluated on observations normalised with
the statistics it was trained with.

    pip install 'tpsim[rl]'
    nice -n 10 python examples/ppo_crossroad.py --timesteps 60000 --eval-episodes 50 --out results/ppo_crossroad   # ~20 min on 2 cores

Stable-Baselines3 steps its own ``VecEnv`` type, so ``SB3VecEnv`` below adapts gymnasium's
vector env (same-step autoreset, the last observation handed over as SB3 expects).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.vector import AutoresetMode
from gymnasium.wrappers import FilterObservation, FlattenObservation
from stable_baselines3 import PPO
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.vec_env import VecEnv, VecMonitor, VecNormalize

import tpsim  # noqa: F401  (registers the env ids)

ENV_ID = "tpsim/Crossroad-v0"
PREDICTION_KEYS = ("pred_xy", "pred_sigma", "has_sigma")


def observation_wrapper(predictions: bool):
    """The wrapper turning the env's Dict observation into the policy's flat vector."""

    def wrap(env: gym.Env) -> gym.Env:
        if not predictions:
            keep = [k for k in env.observation_space.spaces if k not in PREDICTION_KEYS]
            env = FilterObservation(env, keep)
        return FlattenObservation(env)

    return wrap


class SB3VecEnv(VecEnv):
    """Stable-Baselines3's ``VecEnv`` interface over a gymnasium ``VectorEnv`` in same-step autoreset."""

    def __init__(self, venv: gym.vector.VectorEnv) -> None:
        self.venv = venv
        super().__init__(venv.num_envs, venv.single_observation_space, venv.single_action_space)
        self._actions: np.ndarray | None = None

    def reset(self) -> np.ndarray:
        seeds = list(self._seeds) if any(s is not None for s in self._seeds) else None
        obs, _ = self.venv.reset(seed=seeds)
        self._reset_seeds()
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = actions

    def step_wait(self):
        obs, reward, term, trunc, info = self.venv.step(self._actions)
        done = term | trunc
        infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        for i in range(self.num_envs):
            if done[i]:
                infos[i]["terminal_observation"] = info["final_obs"][i]
                infos[i]["TimeLimit.truncated"] = bool(trunc[i] and not term[i])
        return obs, reward.astype(np.float32), done, infos

    def close(self) -> None:
        self.venv.close()

    def get_attr(self, attr_name: str, indices=None) -> list[Any]:
        return list(self.venv.get_attr(attr_name))

    def set_attr(self, attr_name: str, value: Any, indices=None) -> None:
        self.venv.set_attr(attr_name, value)

    def env_method(self, method_name: str, *args, indices=None, **kwargs) -> list[Any]:
        return list(self.venv.call(method_name, *args, **kwargs))

    def env_is_wrapped(self, wrapper_class, indices=None) -> list[bool]:
        return [False] * self.num_envs


class Curve(BaseCallback):
    """Collects (timestep, episode return) of every finished training episode."""

    def __init__(self) -> None:
        super().__init__()
        self.points: list[tuple[int, float]] = []

    def _on_step(self) -> bool:
        for info in self.locals["infos"]:
            if "episode" in info:
                self.points.append((self.num_timesteps, float(info["episode"]["r"])))
        return True


class PolicyPlanner:
    """A trained policy behind the planner interface of ``tpsim.planning.closed_loop.run_episode``."""

    def __init__(self, model: PPO, norm: VecNormalize) -> None:
        self.model, self.norm = model, norm

    def act(self, obs: np.ndarray) -> np.ndarray:
        action, _ = self.model.predict(self.norm.normalize_obs(obs), deterministic=True)
        return action


def train(predictions: bool, timesteps: int, n_envs: int, seed: int, density: float,
          collision_penalty: float) -> tuple[PPO, VecNormalize, list[tuple[int, float]]]:
    """PPO trained on ``n_envs`` async crossroad envs (env seeds ``seed .. seed + n_envs - 1``); also
    returns the observation normalisation it was trained with."""
    venv = gym.make_vec(ENV_ID, num_envs=n_envs, vectorization_mode="async", wrappers=[observation_wrapper(predictions)],
                        vector_kwargs={"autoreset_mode": AutoresetMode.SAME_STEP}, predictor="cv", density=density,
                        config={"collision_penalty": collision_penalty})
    env = VecNormalize(VecMonitor(SB3VecEnv(venv)), norm_obs=True, norm_reward=True)
    env.seed(seed)
    n_steps = min(256, max(16, timesteps // n_envs))
    model = PPO("MlpPolicy", env, n_steps=n_steps, batch_size=n_steps * n_envs // 4, seed=seed, verbose=0)
    curve = Curve()
    model.learn(total_timesteps=timesteps, callback=curve)
    env.training = False  # frozen statistics from here on
    env.close()
    return model, env, curve.points


def evaluate_policy(model: PPO, norm: VecNormalize, predictions: bool, episodes: int, seed: int, density: float,
                    collision_penalty: float) -> dict[str, Any]:
    """plan-eval's metrics of the policy on seeds ``seed .. seed + episodes - 1``."""
    from tpsim.planning.closed_loop import run_episode
    from tpsim.planning.summary import summarize

    env = observation_wrapper(predictions)(gym.make(ENV_ID, predictor="cv", density=density,
                                                    config={"collision_penalty": collision_penalty}))
    try:
        logs = [run_episode(env, PolicyPlanner(model, norm), s) for s in range(seed, seed + episodes)]
    finally:
        env.close()
    return summarize(logs)


def plot(curves: dict[str, list[tuple[int, float]]], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    for name, pts in curves.items():
        if pts:
            t, r = np.array(pts).T
            k = max(1, len(r) // 10)
            smooth = np.convolve(r, np.ones(k) / k, mode="valid")
            ax.plot(t[k - 1:], smooth, label=name)
    ax.set_xlabel("timesteps")
    ax.set_ylabel("episode return (moving mean)")
    if any(curves.values()):
        ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--timesteps", type=int, default=20000)
    ap.add_argument("--n-envs", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--density", type=float, default=1.0)
    ap.add_argument("--eval-episodes", type=int, default=20)
    ap.add_argument("--eval-seed", type=int, default=1000, help="first evaluation seed (apart from training's)")
    ap.add_argument("--collision-penalty", type=float, default=100.0, help="the env's collision_penalty (its default: 10)")
    ap.add_argument("--out", type=Path, default=Path("runs/ppo_crossroad"))
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    curves, rows = {}, {}
    for name, predictions in (("with predictions", True), ("without predictions", False)):
        model, norm, curves[name] = train(predictions, args.timesteps, args.n_envs, args.seed, args.density, args.collision_penalty)
        rows[name] = evaluate_policy(model, norm, predictions, args.eval_episodes, args.eval_seed, args.density,
                                     args.collision_penalty)
        print(f"{name}: at-fault collisions {rows[name]['at_fault_collision_rate']:.3f}, "
              f"route completion {rows[name]['route_completion']:.2f}, progress {rows[name]['mean_progress']:.2f}", flush=True)
    plot(curves, args.out / "learning_curve.png")
    keys = ("at_fault_collision_rate", "collision_rate", "route_completion", "mean_progress", "mean_episode_min_ttc")
    from tpsim.format import provenance

    command = " ".join(["python examples/ppo_crossroad.py", *(argv if argv is not None else sys.argv[1:])])
    env = provenance.envelope(command, files=["learning_curve.png"], root=Path(__file__).resolve().parents[1])
    lines = [provenance.md_header(env), f"# PPO on {ENV_ID}: {args.timesteps} timesteps, {args.n_envs} async envs, seed {args.seed}, "
             f"evaluated on {args.eval_episodes} episodes from seed {args.eval_seed}", "",
             f"Collision penalty {args.collision_penalty:g} (the env's default: 10); observations and rewards normalised "
             "by VecNormalize. Rates with Wilson 95 % intervals, means with bootstrap 95 % intervals.", "",
             "| observation | " + " | ".join(keys) + " |", "|---" * (len(keys) + 1) + "|"]
    for name, s in rows.items():
        lines.append(f"| {name} | " + " | ".join(f"{s[k]:.3f} [{s[k + '_ci95'][0]:.3f}, {s[k + '_ci95'][1]:.3f}]" for k in keys) + " |")
    (args.out / "ppo_crossroad.md").write_text("\n".join(lines) + "\n")
    (args.out / "ppo_crossroad.json").write_text(json.dumps({"args": {k: str(v) for k, v in vars(args).items()},
                                                              "results": rows, "curves": curves, provenance.KEY: env},
                                                             indent=1) + "\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
