"""Renders the training and validation frames through weldbench-cli simulate (the scan
simulator's frames, DESIGN §4.1), randomised widely, and stores each at the network's
scale (preprocess.py) beside its weld mask (the fraction of each scaled pixel that is weld).

    render_data.py --cli build/release/app/cli/weldbench-cli --out DIR --split train|validation --count N

Training uses seeds 1..N per shape family and no cables; validation uses seeds from
1000000 up and adds cables (a clutter kind training never sees) to every other frame."""
import argparse
import json
import os
import random
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import cv2
import numpy as np

import preprocess

SHAPES = ["tjoint", "pipe", "narrow-seam", "curved-vgroove", "saddle"]


def shape_options(shape, r):
    o = {"random-pose": "true", "view-tilt-deg": r.uniform(0, 35), "view-azimuth-deg": r.uniform(-180, 180),
         "spacing-mm": r.uniform(0.15, 0.3), "noise-mm": r.uniform(0.01, 0.06)}
    if shape == "tjoint":
        leg = r.uniform(4, 10)
        o.update({"angle-deg": r.uniform(75, 105), "leg-height-mm": leg, "leg-width-mm": leg * r.uniform(0.8, 1.25),
                  "convexity-mm": r.uniform(-0.5, 1.5), "clamps": r.randint(0, 2), "spatter": r.choice([0, 200])})
    elif shape == "saddle":
        R = r.uniform(30, 70)
        o.update({"main-radius-mm": R, "branch-radius-mm": r.uniform(0.35, 0.8) * R})
    elif shape == "pipe":
        R = r.uniform(30, 70)
        o.update({"main-radius-mm": R, "branch-radius-mm": r.uniform(0.35, 0.8) * R,
                  "axis-angle-deg": r.uniform(65, 90), "seam-width-mm": r.uniform(0.8, 2.5)})
    elif shape == "narrow-seam":
        o.update({"path": r.choice(["straight", "s_curve"]), "gap-mm": r.uniform(0.4, 1.2),
                  "s-amplitude-mm": r.uniform(3, 20), "spacing-mm": r.uniform(0.12, 0.2)})
    elif shape == "curved-vgroove":
        o.update({"opening-angle-deg": r.uniform(35, 70), "depth-mm": r.uniform(4, 14),
                  "curve-amplitude-mm": r.choice([0, r.uniform(2, 20)]), "root-gap-mm": r.uniform(0, 2.5),
                  "root-gap-end-mm": r.uniform(0, 3)})
    return o


def render_options(r, split, index):
    o = {"exposure": r.uniform(0.5, 2.3), "light-offset-mm": r.uniform(0, 400), "ambient": r.uniform(0.05, 0.3),
         "specular": r.uniform(0, 2), "shininess": r.uniform(10, 300), "texture": r.uniform(0, 0.4),
         "scratches": r.uniform(0, 0.8), "seam-contrast": r.choice([r.uniform(0.3, 0.95), r.uniform(-0.6, 0.95)]),
         "shadows": r.choice(["true", "false"]), "vignetting": r.uniform(0, 0.5), "read-noise": r.uniform(0, 5),
         "shot-noise": r.uniform(0, 1.5), "distortion-k1": r.uniform(-0.08, 0.08),
         "clutter-objects": r.randint(0, 5), "clutter-spatter": r.choice([0, r.randint(0, 800)]),
         "clutter-glare": r.randint(0, 4)}
    if r.random() < 0.4:
        o.update({"motion-blur-px": r.uniform(1, 4), "motion-blur-deg": r.uniform(-180, 180)})
    if split == "validation" and index % 2 == 1:
        o["clutter-cables"] = r.randint(1, 2)
    return o


def render(cli, out, split, shape, seed, index):
    r = random.Random(f"{split}/{shape}/{seed}")
    opts = {"seed": seed}
    opts.update(shape_options(shape, r))
    opts.update(render_options(r, split, index))
    opts = {k: round(v, 4) if isinstance(v, float) else v for k, v in opts.items()}
    name = f"{shape}_{seed}"
    prefix = os.path.join(out, name)
    args = [cli, "simulate", shape, "--frame", prefix]
    for k, v in opts.items():
        args += ["--" + k, str(v)]
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != 0:
        return name, p.stderr.strip()
    os.remove(prefix + ".pcd")
    image = cv2.imread(prefix + ".png", cv2.IMREAD_UNCHANGED)
    labels = cv2.imread(prefix + "_labels.png", cv2.IMREAD_UNCHANGED)
    weld = (labels == 1).astype(np.float32)
    x = preprocess.scale(preprocess.grey8(image))
    y = preprocess.scale(weld)
    np.savez_compressed(prefix + ".npz", image=x, weld=(y * 255 + 0.5).astype(np.uint8))
    # The options as the library takes them (simulateFrame): the C++ accuracy test renders
    # the validation frames again from this list.
    params = {k.replace("-", "_"): (v == "true") if v in ("true", "false") else v for k, v in opts.items()}
    with open(prefix + "_options.json", "w") as f:
        json.dump({"name": name, "shape": shape, "params": params}, f, sort_keys=True)
    if split == "train":  # the full-size files are needed for validation only
        for ext in (".png", "_labels.png", ".yaml", "_truth.json"):
            os.remove(prefix + ext)
    return name, None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--split", choices=["train", "validation"], required=True)
    ap.add_argument("--count", type=int, required=True, help="frames per shape family")
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    first = 1 if a.split == "train" else 1000000
    work = [(s, first + i, i) for i in range(a.count) for s in SHAPES]
    failed = 0
    with ThreadPoolExecutor(a.jobs) as pool:
        for k, (name, err) in enumerate(pool.map(lambda w: render(a.cli, a.out, a.split, *w), work)):
            if err:
                failed += 1
                print(f"{name}: {err}", file=sys.stderr)
            if k % 20 == 0:
                print(f"{a.split}: {k + 1}/{len(work)}", flush=True)
    print(f"{a.split}: {len(work) - failed} frames, {failed} refused by the simulator")
    frames = []
    for shape, seed, _ in work:
        path = os.path.join(a.out, f"{shape}_{seed}_options.json")
        if os.path.exists(path):
            with open(path) as f:
                frames.append(json.load(f))
    with open(os.path.join(a.out, a.split + ".json"), "w") as f:
        json.dump({"split": a.split, "frames": frames}, f, indent=1, sort_keys=True)


if __name__ == "__main__":
    main()
