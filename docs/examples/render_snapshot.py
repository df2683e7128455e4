#!/usr/bin/env python3
"""Render Ejecta HDF5 snapshots as pictures of an impact (h5py + matplotlib).

Draws the particles in a thin slab around a plane through the centre of mass, coloured by a
field, with equal aspect and axes in km:

    python3 docs/examples/render_snapshot.py output/quickstart/snapshot_0005.h5 -o impact.png
    python3 docs/examples/render_snapshot.py output/quickstart/snapshot_0005.h5 --field velocity --slab 0.2
    python3 docs/examples/render_snapshot.py --time-series output/quickstart/snapshot_000{0,2,5}.h5 -o series.png

Several snapshots make a row of panels (the time series) with shared axes and one colour scale.
The snapshot layout is the README's "Outputs": SPH particles are PartType0 (gravity-only
particles PartType1), values are SI, and Coordinates are written shifted by the Header
attribute Shift. Exit codes: 0 ok, 1 failure (a module missing), 2 bad input.
"""
import argparse
import os
import sys
import textwrap

# name: (dataset, colour-bar label, scale); scale is "log", "linear" or "category".
FIELDS = {
    "density": ("Densities", "density [kg/m$^3$]", "log"),
    "material": ("MaterialIDs", "material", "category"),
    "body": ("BodyIDs", "body the particle started in", "category"),
    "internal-energy": ("InternalEnergies", "specific internal energy [J/kg]", "log"),
    "velocity": ("Velocities", "speed [km/s]", "linear"),
    "pressure": ("Pressures", "pressure [MPa]", "linear"),
    "bound": ("BoundFlags", "bound to the largest remnant", "category"),
}
PLANES = {"xy": 2, "xz": 1, "yz": 0}  # named plane: index of its normal axis
AXIS_NAMES = "xyz"
G = 6.6743e-11


def parse_args(argv):
    p = argparse.ArgumentParser(
        description="Render Ejecta snapshots: particles in a slab around a plane through the "
                    "centre of mass, coloured by a field.",
        epilog="fields: " + ", ".join(FIELDS))
    p.add_argument("snapshots", nargs="+", metavar="SNAPSHOT", help="snapshot_NNNN.h5 file(s)")
    p.add_argument("-o", "--output", help="PNG to write (default: the first snapshot's name with .png)")
    p.add_argument("--field",
                   help="colouring: " + ", ".join(FIELDS) + " (default: density, log scale; velocity "
                        "for gravity-only snapshots, which have no density)")
    p.add_argument("--slab", type=float, default=0.1, metavar="W",
                   help="half-thickness of the slab in target radii (Scene/Radius; default 0.1)")
    p.add_argument("--plane", default="auto", choices=["auto"] + list(PLANES),
                   help="auto (default): normal to the total angular momentum, or xy when it is "
                        "negligible (a head-on impact without offset)")
    p.add_argument("--extent", type=float, metavar="KM",
                   help="half-width of the view in km (default: from the particles, 1.5-6 target radii)")
    p.add_argument("--time-series", action="store_true",
                   help="a row of panels, one per snapshot in time order (implied by several snapshots)")
    p.add_argument("--title", metavar="TEXT",
                   help="text before the slab description in the figure's title (default: the snapshot's folder)")
    p.add_argument("--dpi", type=int, default=110, help="resolution of the PNG (default 110)")
    a = p.parse_args(argv)
    if a.field is not None and a.field not in FIELDS:
        p.error(f"unknown field '{a.field}' (known: {', '.join(FIELDS)})")
    for s in a.snapshots:
        if not os.path.isfile(s):
            p.error(f"no such snapshot: {s}")
    if a.slab <= 0:
        p.error("--slab must be > 0")
    if a.extent is not None and a.extent <= 0:
        p.error("--extent must be > 0")
    return p, a


def names_from_scenario(text, section):
    """Keys of a top-level section of the resolved scenario (block YAML), in file order: the
    order of MaterialIDs and BodyIDs."""
    names, inside = [], False
    for line in text.splitlines():
        if line and not line[0].isspace():
            inside = line.startswith(section + ":")
        elif inside and line.startswith("  ") and not line[2].isspace() and ":" in line:
            names.append(line.strip().split(":")[0])
    return names


def read_snapshot(path, field, error):
    """Positions [m], masses, the field's values and the scene's numbers of one snapshot."""
    import h5py
    import numpy as np
    dataset, _, _ = FIELDS[field]
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        error(f"{path}: not an HDF5 file ({e})")
    with f:
        group = next((g for g in ("PartType0", "PartType1") if g in f), None)
        if group is None or "Header" not in f:
            error(f"{path}: not an Ejecta snapshot (no Header and PartType0/PartType1)")
        p = f[group]
        if dataset not in p:
            have = [k for k, (d, _, _) in FIELDS.items() if d in p]
            error(f"{path}: {group} has no {dataset} for --field {field} "
                  f"(this snapshot has: {', '.join(have)})")
        header = f["Header"].attrs
        x = p["Coordinates"][:] - header["Shift"]
        snap = {"path": path, "x": x, "m": p["Masses"][:], "v": p["Velocities"][:],
                "time": float(header["Time"]), "group": group}
        value = p[dataset][:]
        if field == "velocity":
            value = np.linalg.norm(value, axis=1) / 1e3
        elif field == "pressure":
            value = value / 1e6
        snap["value"] = value
        scene = f["Scene"].attrs if "Scene" in f else {}
        r = np.sqrt(((x - np.average(x, axis=0, weights=snap["m"])) ** 2).sum(axis=1))
        snap["radius"] = float(scene.get("Radius", np.percentile(r, 90)))
        snap["spacing"] = float(scene.get("Spacing", 0.0)) or None
        snap["t_grav"] = 1 / np.sqrt(G * scene["MeanDensity"]) if "MeanDensity" in scene else None
        text = f["Parameters"].attrs.get("scenario", "") if "Parameters" in f else ""
        snap["labels"] = names_from_scenario(text.decode() if isinstance(text, bytes) else text,
                                             {"material": "materials", "body": "bodies"}.get(field, "-"))
    return snap


def viewing_plane(snap, plane):
    """Unit normal n and in-plane axes e1, e2 (right-handed), with their axis labels."""
    import numpy as np
    eye = np.eye(3)
    if plane == "auto":
        m, x, v = snap["m"], snap["x"], snap["v"]
        c = np.average(x, axis=0, weights=m)
        u = np.average(v, axis=0, weights=m)
        lever = np.cross(x - c, v - u) * m[:, None]
        L, scale = lever.sum(axis=0), np.linalg.norm(lever, axis=1).sum()
        if scale == 0 or np.linalg.norm(L) < 1e-3 * scale:
            plane = "xy"
        else:
            n = L / np.linalg.norm(L)
            k = int(np.argmax(abs(n)))
            if abs(n[k]) > np.cos(np.radians(2)):  # within 2 degrees of an axis: that plane
                plane = {2: "xy", 1: "xz", 0: "yz"}[k]
            else:
                e1 = eye[0] - n * n[0] if abs(n[0]) < 0.9 else eye[1] - n * n[1]
                e1 /= np.linalg.norm(e1)
                e2 = np.cross(n, e1)
                along = ["along (" + ", ".join(f"{c:.2f}" for c in e) + ") [km]" for e in (e1, e2)]
                return n, e1, e2, along[0], along[1], "the distance from the plane normal to L"
    k = PLANES[plane]
    a, b = [i for i in range(3) if i != k]
    return eye[k], eye[a], eye[b], f"{AXIS_NAMES[a]} [km]", f"{AXIS_NAMES[b]} [km]", f"|{AXIS_NAMES[k]}|"


def main(argv=None):
    parser, args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        import h5py
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib import colors, ticker
        import numpy as np
    except ImportError as e:
        print(f"render_snapshot.py: needs h5py, matplotlib and numpy ({e}); "
              "Debian: apt-get install python3-h5py python3-matplotlib", file=sys.stderr)
        return 1

    if args.field is None:
        try:
            with h5py.File(args.snapshots[0], "r") as f:
                args.field = "density" if "Densities" in f.get("PartType0", {}) else "velocity"
        except OSError:
            args.field = "density"  # read_snapshot reports the file
    snaps = sorted((read_snapshot(s, args.field, parser.error) for s in args.snapshots),
                   key=lambda s: s["time"])
    _, label, scale = FIELDS[args.field]
    first = snaps[0]
    n, e1, e2, xlabel, ylabel, slab_name = viewing_plane(first, args.plane)
    half = args.slab * first["radius"]
    centre = np.average(first["x"], axis=0, weights=first["m"])

    # The slab of each snapshot about the plane through its centre of mass, in km, drawn far
    # side first (seen from +n) so that the near layer is on top.
    panels = []
    for s in snaps:
        d = s["x"] - np.average(s["x"], axis=0, weights=s["m"])
        depth = d @ n
        keep = np.flatnonzero(abs(depth) < half)
        keep = keep[np.argsort(depth[keep])]
        rel = s["x"][keep] - centre
        panels.append((rel @ e1 / 1e3, rel @ e2 / 1e3, s["value"][keep]))

    # One view and one colour scale for every panel.
    r_km = first["radius"] / 1e3
    if args.extent:
        extent = args.extent
    else:
        # Both bodies whole at t = 0, and most of the particles later on.
        reach = [(s["time"], np.hypot(a, b)) for s, (a, b, _) in zip(snaps, panels) if a.size]
        wanted = max([0.0] + [1.05 * r.max() if t == 0 else np.percentile(r, 95) for t, r in reach])
        extent = float(np.clip(wanted, 1.5 * r_km, 6 * r_km))
    values = np.concatenate([v[(abs(a) < extent) & (abs(b) < extent)] for a, b, v in panels]).astype(float)
    if scale == "category":
        ids = np.unique(np.concatenate([np.unique(s["value"]) for s in snaps])).astype(int)
        count = 2 if args.field == "bound" else max(int(ids.max()) + 1, 1)
        names = first["labels"] if len(first["labels"]) >= count else \
            (["unbound", "bound"] if args.field == "bound" else [f"{args.field} {i}" for i in range(count)])
        cmap = colors.ListedColormap(plt.get_cmap("tab10").colors[:count])
        norm = colors.BoundaryNorm(np.arange(count + 1) - 0.5, count)
    elif scale == "log":
        positive = values[values > 0]
        vmax = float(positive.max()) if positive.size else 1.0
        vmin = float(np.percentile(positive, 1)) if positive.size else vmax / 10
        if args.field == "internal-energy":
            vmin = max(vmin, vmax * 1e-4)  # cold material (u = 0) at the bottom of the scale
        cmap, norm = plt.get_cmap("inferno" if args.field == "internal-energy" else "viridis"), \
            colors.LogNorm(vmin=vmin, vmax=max(vmax, vmin * 1.01), clip=True)
    else:
        lo = 0.0 if args.field == "velocity" else float(np.percentile(values, 0.5)) if values.size else 0.0
        hi = float(np.percentile(values, 99.5)) if values.size else 1.0
        cmap, norm = plt.get_cmap("plasma"), colors.Normalize(vmin=lo, vmax=hi if hi > lo else lo + 1)

    width = max(3.4 * len(panels) + 1.2, 5.6)
    fig, axes = plt.subplots(1, len(panels), figsize=(width, 3.9), sharex=True, sharey=True,
                             squeeze=False, layout="constrained")
    axes = axes[0]
    artists = []
    for ax, s, (a, b, val) in zip(axes, snaps, panels):
        c = np.maximum(val, norm.vmin) if scale == "log" else val
        artists.append(ax.scatter(a, b, c=c, cmap=cmap, norm=norm, s=4, linewidths=0, rasterized=True))
        ax.set_xlim(-extent, extent)
        ax.set_ylim(-extent, extent)
        ax.set_aspect("equal")
        ax.set_xlabel(xlabel)
        title = f"t = {s['time'] / 3600:.2f} h"
        if s["t_grav"]:
            title += f"  ({s['time'] / s['t_grav']:.2f} $t_{{grav}}$)"
        ax.set_title(title, fontsize=10)
        ax.tick_params(labelsize=8)
    axes[0].set_ylabel(ylabel)
    bar = fig.colorbar(artists[0], ax=list(axes), shrink=0.9, pad=0.02)
    bar.set_label(label)
    if scale == "category":
        bar.set_ticks(range(count))
        bar.set_ticklabels(names[:count])
    elif scale == "log" and norm.vmax / norm.vmin < 1e3:  # plain numbers: 200, 300, 500, ...
        bar.locator = ticker.LogLocator(subs=range(1, 10) if norm.vmax / norm.vmin < 10 else (1, 2, 5))
        bar.formatter = ticker.FormatStrFormatter("%g")
        bar.minorlocator = ticker.NullLocator()
        bar.update_ticks()
    where = args.title if args.title is not None else \
        os.path.basename(os.path.dirname(os.path.abspath(first["path"])))
    heading = (f"{where}: {first['group']} particles with {slab_name} < {half / 1e3:.0f} km "
             f"({args.slab:g} target radii) from the centre of mass")
    fig.suptitle(textwrap.fill(heading, int(12 * width)), fontsize=10)

    # Markers about 0.8 node spacings across, from the axes' size on the page.
    fig.canvas.draw()
    points_per_km = axes[0].get_window_extent().width * 72 / fig.dpi / (2 * extent)
    spacing_km = (first["spacing"] or 2 * first["radius"] / 16) / 1e3
    size = max(0.8 * spacing_km * points_per_km, 1.0) ** 2
    for art in artists:
        art.set_sizes([size])

    out = args.output or os.path.splitext(args.snapshots[0])[0] + ".png"
    fig.savefig(out, dpi=args.dpi)
    counts = ", ".join(f"{len(p[0])} particles at t = {s['time'] / 3600:.2f} h" for s, p in zip(snaps, panels))
    print(f"{out}: {len(panels)} panel(s), field {args.field}, {counts}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
