"""How much the observed positions alone leave to learn, with and without agent frames.

Command: .venv/bin/python -m benchmarks.frame_probe [--epochs 30] [--threads 1]

A throwaway per-agent model, not a tpsim predictor: a two-layer MLP from an agent's four observed
positions (obs 4) to its six future offsets from constant velocity, trained on the mean
displacement error over every fully observed agent of the real train split (windows of stride 1),
scored by WSADE on the test split against constant velocity. ``frame=agent`` turns each agent's
inputs and outputs into its own frame (x along its last displacement), ``frame=scene`` leaves them
in the world's axes. Prints WSADE every 5 epochs (results/tp_experiments.md, second round).
"""

from __future__ import annotations

import argparse

import numpy as np

from tpsim.datasets.splits import apollo_dir, load_split
from tpsim.datasets.windows import cut_windows
from tpsim.format.tracks import CHALLENGE_WEIGHTS, Category

OBS, PRED = 4, 6
WEIGHTS = np.array(
    [CHALLENGE_WEIGHTS[c] for c in (Category.VEHICLE, Category.PEDESTRIAN, Category.BICYCLE)]
)


def agents(split: str, stride: int | None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Observed ``[A, OBS, 2]``, future ``[A, PRED, 2]`` and class ``[A]`` of the scored agents."""
    xs, ys, cs = [], [], []
    for tracks in load_split(apollo_dir() / "prediction_train", split):
        for w in cut_windows(tracks, OBS, PRED, stride=stride):
            s = w.scored
            xs.append(w.positions[s, :OBS])
            ys.append(w.positions[s, OBS:])
            t = w.object_type[s]
            cs.append(np.where(t <= 2, 0, np.where(t == 3, 1, 2)))
    return np.concatenate(xs), np.concatenate(ys), np.concatenate(cs)


def frames(x: np.ndarray, agent: bool) -> np.ndarray:
    """``[A, 2, 2]`` world -> agent rotations (identity for ``agent=False``)."""
    d = x[:, -1] - x[:, -2]
    whole = x[:, -1] - x[:, 0]
    d = np.where((np.linalg.norm(d, axis=1) < 1e-3)[:, None], whole, d)
    ang = np.arctan2(d[:, 1], d[:, 0]) if agent else np.zeros(len(x))
    c, s = np.cos(ang), np.sin(ang)
    return np.stack([np.stack([c, s], -1), np.stack([-s, c], -1)], -2)


def cv(x: np.ndarray) -> np.ndarray:
    return x[:, -1:] + (x[:, -1] - x[:, -2])[:, None] * np.arange(1, PRED + 1)[None, :, None]


def features(x: np.ndarray, c: np.ndarray, rot: np.ndarray) -> np.ndarray:
    loc = np.einsum("nij,ntj->nti", rot, x - x[:, -1:])
    disp = np.diff(loc, axis=1)
    speed = np.linalg.norm(disp, axis=-1)
    return np.concatenate(
        [loc[:, :-1].reshape(len(x), -1), disp.reshape(len(x), -1), speed, speed**2, np.eye(3)[c]],
        1,
    )


def wsade(pred: np.ndarray, truth: np.ndarray, c: np.ndarray) -> float:
    ade = np.linalg.norm(pred - truth, axis=-1).mean(axis=1)
    return float(sum(WEIGHTS[k] * ade[c == k].mean() for k in range(3)))


def run(agent: bool, epochs: int, train, test) -> None:
    import torch

    (xt, yt, ct), (xe, ye, ce) = train, test
    rt, re = frames(xt, agent), frames(xe, agent)
    a = torch.tensor(features(xt, ct, rt), dtype=torch.float32)
    b = torch.tensor(
        np.einsum("nij,ntj->nti", rt, yt - cv(xt)).reshape(len(xt), -1), dtype=torch.float32
    )
    ae = torch.tensor(features(xe, ce, re), dtype=torch.float32)
    torch.manual_seed(0)
    net = torch.nn.Sequential(
        torch.nn.Linear(a.shape[1], 128),
        torch.nn.ReLU(),
        torch.nn.Linear(128, 128),
        torch.nn.ReLU(),
        torch.nn.Linear(128, 2 * PRED),
    )
    torch.nn.init.zeros_(net[-1].weight)
    torch.nn.init.zeros_(net[-1].bias)
    opt = torch.optim.Adam(net.parameters(), 1e-3)
    gen = torch.Generator().manual_seed(0)
    for epoch in range(epochs):
        perm = torch.randperm(len(a), generator=gen)
        for i in range(0, len(a), 256):
            idx = perm[i : i + 256]
            loss = (net(a[idx]).view(-1, PRED, 2) - b[idx].view(-1, PRED, 2)).norm(dim=-1).mean()
            opt.zero_grad()
            loss.backward()
            opt.step()
        if epoch % 5 == 4:
            with torch.no_grad():
                off = net(ae).numpy().reshape(-1, PRED, 2)
            pred = cv(xe) + np.einsum("nji,ntj->nti", re, off)
            print(
                f"frame={'agent' if agent else 'scene'} epoch {epoch + 1}: WSADE "
                f"{wsade(pred, ye, ce):.3f} m",
                flush=True,
            )


def main() -> None:
    import torch

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--epochs", type=int, default=30)
    ap.add_argument("--threads", type=int, default=1)
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    train, test = agents("train", 1), agents("test", None)
    print(
        f"{len(train[0])} training agents, {len(test[0])} test agents; "
        f"constant velocity WSADE {wsade(cv(test[0]), test[1], test[2]):.3f} m"
    )
    for agent in (True, False):
        run(agent, args.epochs, train, test)


if __name__ == "__main__":
    main()
