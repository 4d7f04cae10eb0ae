"""Rebuild the shipped networks: ``python -m tpsim.simulators.sumo.netbuild [NAME ...]``.

Each network in ``sumo_nets/`` is kept as plain XML (``<name>.nod.xml``, ``.edg.xml``,
``.typ.xml``) plus a netconvert configuration ``<name>.netccfg``; this runs
``netconvert -c <name>.netccfg`` for each, writing ``<name>.net.xml`` beside it.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from tpsim.simulators.sumo.tools import nets_dir, run_tool


def build_network(config: Path) -> Path:
    """Run netconvert on one ``.netccfg``; returns the ``.net.xml`` it writes."""
    run_tool("netconvert", ["-c", config.name], cwd=config.parent)
    return config.with_name(config.name.replace(".netccfg", ".net.xml"))


def netgenerate(out: Path, args: list[str]) -> Path:
    """Run netgenerate with ``args`` (e.g. ``--grid --grid.number 3``) writing ``out``."""
    out.parent.mkdir(parents=True, exist_ok=True)
    run_tool("netgenerate", [*args, "--output-file", str(out), "--no-warnings"])
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", help="networks to rebuild (default: all in sumo_nets/)")
    opts = parser.parse_args(argv)
    nets = nets_dir()
    configs = sorted(nets.glob("*.netccfg"))
    if opts.names:
        configs = [nets / f"{n}.netccfg" for n in opts.names]
    for cfg in configs:
        print(f"built {build_network(cfg).relative_to(nets.parent)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
