"""PPO on tpsim/Crossroad-v0 with and without the prediction features, perception in the loop,
several seeds.

Trains Stable-Baselines3's PPO on ``gymnasium.make_vec(..., vectorization_mode="async")`` (one
SUMO process per env), for each training seed twice: once seeing the K nearest road users *and*
their predicted futures (``pred_xy``, ``pred_sigma``; CV by default), once with the predictions
filtered out of the observation. Both variants of a seed use the same env seeds and the same PPO
seed. The road users reach the policy (and the predictor) through the perception in the loop
(``--observation``, default ``apollo``: noisy boxes, misses, fragments, range). Writes the learning
curves (every seed, and the mean over seeds) and evaluates every policy with ``tpsim plan-eval``'s
metrics (``tpsim.planning.summary``) on the same evaluation seeds.

Two choices make the comparison meaningful. The collision penalty is raised from the env's 10 to
100 (``--collision-penalty``): with 10, a crash costs less than the progress reward of waiting for a
gap, so PPO's best policy drives through whatever it sees and predictions cannot help it.
Observations and rewards are normalised by SB3's ``VecNormalize`` (positions in metres and
speeds in m/s span very different ranges); the policy is evaluated on observations normalised with
the statistics it was trained with.

    pip install 'tpsim[rl]'
    nice -n 10 python examples/ppo_crossroad.py --timesteps 60000 --seeds 0,1,2 --eval-episodes 50
        --out results/ppo_crossroad
    # or one seed per job, then one report:
    nice -n 10 python examples/ppo_crossroad.py --timesteps 100000 --seeds 0 --eval-episodes 50
        --out runs/ppo/s0   # s1, s2
    python examples/ppo_crossroad.py --combine runs/ppo/s0 runs/ppo/s1 runs/ppo/s2
        --out results/ppo_crossroad

Stable-Baselines3 steps its own ``VecEnv`` type, so ``SB3VecEnv`` below adapts gymnasium's
vector env (same-step autoreset, the last observation handed over as SB3 expects).
"""

from __future__ import annotations

import argparse
import json
import sys
import warnings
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
    """Stable-Baselines3's ``VecEnv`` interface over a gymnasium ``VectorEnv`` in same-step
    autoreset."""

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
    """A trained policy behind the planner interface of
    ``tpsim.planning.closed_loop.run_episode``."""

    def __init__(self, model: PPO, norm: VecNormalize) -> None:
        self.model, self.norm = model, norm

    def act(self, obs: np.ndarray) -> np.ndarray:
        action, _ = self.model.predict(self.norm.normalize_obs(obs), deterministic=True)
        return action


def env_kwargs(args: argparse.Namespace) -> dict[str, Any]:
    """What every env of the example is made with (predictor, perception, family, density,
    penalty)."""
    return {
        "predictor": args.predictor,
        "observation": args.observation,
        "scenario_family": args.family,
        "density": args.density,
        "config": {"collision_penalty": args.collision_penalty},
    }


def train(
    predictions: bool, timesteps: int, n_envs: int, seed: int, kwargs: dict[str, Any]
) -> tuple[PPO, VecNormalize, list[tuple[int, float]]]:
    """PPO trained on ``n_envs`` async crossroad envs (env seeds ``seed .. seed + n_envs - 1``);
    also returns the observation normalisation it was trained with."""
    venv = gym.make_vec(
        ENV_ID,
        num_envs=n_envs,
        vectorization_mode="async",
        wrappers=[observation_wrapper(predictions)],
        vector_kwargs={"autoreset_mode": AutoresetMode.SAME_STEP},
        **kwargs,
    )
    env = VecNormalize(VecMonitor(SB3VecEnv(venv)), norm_obs=True, norm_reward=True)
    env.seed(seed)
    n_steps = min(256, max(16, timesteps // n_envs))
    model = PPO(
        "MlpPolicy", env, n_steps=n_steps, batch_size=n_steps * n_envs // 4, seed=seed, verbose=0
    )
    curve = Curve()
    model.learn(total_timesteps=timesteps, callback=curve)
    env.training = False  # frozen statistics from here on
    env.close()
    return model, env, curve.points


def evaluate_policy(
    model: PPO,
    norm: VecNormalize,
    predictions: bool,
    episodes: int,
    seed: int,
    kwargs: dict[str, Any],
) -> dict[str, Any]:
    """plan-eval's metrics of the policy on seeds ``seed .. seed + episodes - 1``."""
    from tpsim.planning.closed_loop import run_episode
    from tpsim.planning.summary import summarize

    env = observation_wrapper(predictions)(gym.make(ENV_ID, **kwargs))
    try:
        logs = [
            run_episode(env, PolicyPlanner(model, norm), s) for s in range(seed, seed + episodes)
        ]
    finally:
        env.close()
    return summarize(logs)


def binned(points: list[tuple[int, float]], timesteps: int, bins: int = 20) -> np.ndarray:
    """``[bins]`` mean episode return in equal slices of the training steps (NaN where none
    ended)."""
    out = np.full(bins, np.nan)
    if not points:
        return out
    t, r = np.array(points, dtype=np.float64).T
    idx = np.minimum((t / max(timesteps, 1) * bins).astype(int), bins - 1)
    for b in range(bins):
        if (idx == b).any():
            out[b] = r[idx == b].mean()
    return out


def plot(curves: dict[str, dict[int, list[tuple[int, float]]]], timesteps: int, path: Path) -> None:
    """Every seed's binned learning curve (thin) and the mean over seeds (thick), per variant."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    bins = 20
    x = (np.arange(bins) + 0.5) * timesteps / bins
    for i, (name, seeds) in enumerate(curves.items()):
        rows = [binned(pts, timesteps, bins) for pts in seeds.values()]
        for row in rows:
            ax.plot(x, row, color=f"C{i}", alpha=0.3, lw=1)
        if rows:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)  # a bin in which no episode ended
                mean = np.nanmean(np.array(rows), axis=0)
            ax.plot(x, mean, color=f"C{i}", lw=2.5, label=f"{name} (mean of {len(rows)} seeds)")
    ax.set_xlabel("timesteps")
    ax.set_ylabel("episode return (mean per 1/20 of training)")
    if curves:
        ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def flattening(points: list[tuple[int, float]], timesteps: int) -> tuple[float, float]:
    """Mean return over the last fifth of training and its change from the fifth before (a curve
    that has flattened changes by little against the spread of returns)."""
    b = binned(points, timesteps, 5)
    return float(b[-1]), float(b[-1] - b[-2])


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--timesteps", type=int, default=20000)
    ap.add_argument("--n-envs", type=int, default=2)
    ap.add_argument(
        "--seeds", default="0", help="training seeds, comma-separated (each trains both variants)"
    )
    ap.add_argument(
        "--predictor", default="cv", help="the predictor whose forecasts the policy sees"
    )
    ap.add_argument(
        "--observation",
        default="apollo",
        help="perception in the loop: none, apollo, apollo*2, a TOML path",
    )
    ap.add_argument(
        "--family", default="left_turn", help="the crossroad's scenario family: mixed or left_turn"
    )
    ap.add_argument("--density", type=float, default=1.0)
    ap.add_argument("--eval-episodes", type=int, default=20)
    ap.add_argument(
        "--eval-seed", type=int, default=1000, help="first evaluation seed (apart from training's)"
    )
    ap.add_argument(
        "--collision-penalty",
        type=float,
        default=100.0,
        help="the env's collision_penalty (its default: 10)",
    )
    ap.add_argument("--out", type=Path, default=Path("runs/ppo_crossroad"))
    ap.add_argument(
        "--combine",
        type=Path,
        nargs="+",
        help="only combine the reports of earlier runs (their --out folders)",
    )
    args = ap.parse_args(argv)
    if args.combine:
        return combine(args.combine, args.out)
    import torch

    torch.set_num_threads(1)  # a small MLP: more threads only spin on a shared machine
    args.out.mkdir(parents=True, exist_ok=True)
    seeds = [int(x) for x in str(args.seeds).split(",")]
    kwargs = env_kwargs(args)
    variants = (("with predictions", True), ("without predictions", False))
    curves: dict[str, dict[int, list[tuple[int, float]]]] = {name: {} for name, _ in variants}
    rows: dict[str, dict[int, dict[str, Any]]] = {name: {} for name, _ in variants}
    for seed in seeds:
        for name, predictions in variants:
            model, norm, curves[name][seed] = train(
                predictions, args.timesteps, args.n_envs, seed, kwargs
            )
            rows[name][seed] = evaluate_policy(
                model, norm, predictions, args.eval_episodes, args.eval_seed, kwargs
            )
            r = rows[name][seed]
            print(
                f"seed {seed}, {name}: at-fault collisions {r['at_fault_collision_rate']:.3f}, "
                f"route completion {r['route_completion']:.2f}, progress {r['mean_progress']:.2f}",
                flush=True,
            )
    command = " ".join(
        ["python examples/ppo_crossroad.py", *(argv if argv is not None else sys.argv[1:])]
    )
    write_outputs(args.out, {k: str(v) for k, v in vars(args).items()}, curves, rows, [command])
    return 0


def write_outputs(
    out: Path, args: dict[str, str], curves: dict, rows: dict, commands: list[str]
) -> None:
    """ppo_crossroad.md / .json and learning_curve.png of the runs in ``rows`` and ``curves``
    (variant -> seed -> summary / (timestep, return) points); ``commands`` made them."""
    timesteps = int(args["timesteps"])
    plot(curves, timesteps, out / "learning_curve.png")
    keys = (
        "at_fault_collision_rate",
        "collision_rate",
        "route_completion",
        "mean_progress",
        "mean_score",
    )
    seeds = sorted({int(s) for per in rows.values() for s in per})
    from tpsim.format import provenance

    env = provenance.envelope(
        " ; ".join(commands), files=["learning_curve.png"], root=Path(__file__).resolve().parents[1]
    )
    lines = [
        provenance.md_header(env),
        f"# PPO on {ENV_ID} ({args['family']}, perception {args['observation']}): "
        f"{timesteps} timesteps per run, "
        f"{args['n_envs']} async envs, training seeds {', '.join(map(str, seeds))}, "
        f"evaluated on {args['eval_episodes']} "
        f"episodes from seed {args['eval_seed']}",
        "",
        f"Collision penalty {float(args['collision_penalty']):g} (the env's default: 10); "
        "observations and rewards normalised "
        f"by VecNormalize; the prediction features are {args['predictor']}'s forecasts "
        "of the perceived road users. Rates with "
        "Wilson 95 % intervals, means with bootstrap 95 % intervals over the evaluation episodes; "
        "`mean_score` is the "
        "nuPlan-style score with the whole route as the progress reference. "
        "The last two columns: the mean training "
        "return over the last fifth of the run and its change from the fifth before "
        "(a flat curve changes little).",
        "",
        "| observation | seed | " + " | ".join(keys) + " | last fifth's return | its change |",
        "|---" * (len(keys) + 4) + "|",
    ]
    for name in rows:
        for seed, s in sorted(rows[name].items(), key=lambda kv: int(kv[0])):
            last, change = flattening(curves[name][seed], timesteps)
            lines.append(
                f"| {name} | {seed} | "
                + " | ".join(
                    f"{s[k]:.3f} [{s[k + '_ci95'][0]:.3f}, {s[k + '_ci95'][1]:.3f}]" for k in keys
                )
                + f" | {last:.1f} | {change:+.1f} |"
            )
    lines += [
        "",
        "Mean over seeds:",
        "",
        "| observation | " + " | ".join(keys) + " |",
        "|---" * (len(keys) + 1) + "|",
    ]
    for name in rows:
        lines.append(
            f"| {name} | "
            + " | ".join(f"{np.mean([s[k] for s in rows[name].values()]):.3f}" for k in keys)
            + " |"
        )
    (out / "ppo_crossroad.md").write_text("\n".join(lines) + "\n")
    (out / "ppo_crossroad.json").write_text(
        json.dumps(
            {
                "args": args,
                "commands": commands,
                "results": rows,
                "curves": curves,
                provenance.KEY: env,
            },
            indent=1,
            default=float,
        )
        + "\n"
    )
    print(f"wrote {out}")


def combine(folders: list[Path], out: Path) -> int:
    """One report from runs of single seeds (each folder a ``--out`` of this script, same
    settings)."""
    runs = [json.loads((f / "ppo_crossroad.json").read_text()) for f in folders]
    keep = (
        "timesteps",
        "n_envs",
        "predictor",
        "observation",
        "family",
        "density",
        "eval_episodes",
        "eval_seed",
        "collision_penalty",
    )
    for r in runs[1:]:
        diff = [k for k in keep if r["args"][k] != runs[0]["args"][k]]
        if diff:
            raise SystemExit(f"ppo_crossroad: runs differ in {', '.join(diff)}: cannot combine")
    curves: dict = {}
    rows: dict = {}
    for r in runs:
        for name, per in r["results"].items():
            rows.setdefault(name, {}).update(per)
            curves.setdefault(name, {}).update(
                {k: [tuple(p) for p in v] for k, v in r["curves"][name].items()}
            )
    commands = [c for r in runs for c in r.get("commands", [])]
    out.mkdir(parents=True, exist_ok=True)
    write_outputs(
        out,
        runs[0]["args"],
        curves,
        rows,
        [
            *commands,
            "python examples/ppo_crossroad.py --combine "
            + " ".join(map(str, folders))
            + f" --out {out}",
        ],
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
