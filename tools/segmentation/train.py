"""Trains the weld segmentation network (issue 19) on rendered frames, exports it to ONNX
for OpenCV DNN, and writes its provenance and metrics.

    /usr/bin/python3 tools/segmentation/train.py --data DIR --out resources/models

DIR holds train/ and validation/ as render_data.py writes them. Fixed seeds throughout:
the same data and the same command give the same weights (CPU, two threads).
Seed 003's loss: 0.5 Dice + 0.25 Focal (alpha 0.25, gamma 2) + 0.25 weighted IoU, Adam."""
import argparse
import glob
import hashlib
import json
import os
import random
import subprocess
import time

import cv2
import numpy as np
import torch

import preprocess
from weldnet import WeldNet, export_onnx

CROP = 256


def load(folder):
    items = []
    for path in sorted(glob.glob(os.path.join(folder, "*.npz"))):
        z = np.load(path)
        items.append((os.path.basename(path)[:-4], z["image"], z["weld"]))
    return items


def crop(rng, image, weld):
    h, w = image.shape
    if h < CROP or w < CROP:
        ph, pw = max(0, CROP - h), max(0, CROP - w)
        image = cv2.copyMakeBorder(image, 0, ph, 0, pw, cv2.BORDER_CONSTANT, value=0)
        weld = cv2.copyMakeBorder(weld, 0, ph, 0, pw, cv2.BORDER_CONSTANT, value=0)
        h, w = image.shape
    ys, xs = np.nonzero(weld > 127)
    if len(xs) and rng.random() < 0.7:  # most crops hold some weld
        k = rng.randrange(len(xs))
        cx = xs[k] + rng.randint(-CROP // 3, CROP // 3)
        cy = ys[k] + rng.randint(-CROP // 3, CROP // 3)
        x0 = int(np.clip(cx - CROP // 2, 0, w - CROP))
        y0 = int(np.clip(cy - CROP // 2, 0, h - CROP))
    else:
        x0, y0 = rng.randint(0, w - CROP), rng.randint(0, h - CROP)
    return image[y0:y0 + CROP, x0:x0 + CROP], weld[y0:y0 + CROP, x0:x0 + CROP]


def augment(rng, image, weld):
    """Photometric and geometric changes the renderer does not make on its own."""
    k = rng.randrange(4)
    image, weld = np.rot90(image, k), np.rot90(weld, k)
    if rng.random() < 0.5:
        image, weld = image[:, ::-1], weld[:, ::-1]
    x = image.astype(np.float32) / 255.0
    x = np.clip(x, 0, 1) ** rng.uniform(0.6, 1.6)
    x = x * rng.uniform(0.6, 1.4) + rng.uniform(-0.15, 0.15)
    if rng.random() < 0.3:
        x = cv2.GaussianBlur(x, (0, 0), rng.uniform(0.3, 1.2))
    x = x + np.float32(rng.uniform(0, 0.03)) * np.random.default_rng(rng.randrange(1 << 30)).standard_normal(
        x.shape).astype(np.float32)
    x = np.round(np.clip(x, 0, 1) * 255) / 255  # an 8-bit image again
    return np.ascontiguousarray(x, dtype=np.float32), np.ascontiguousarray(weld, dtype=np.float32) / 255.0


def loss_fn(p, t):
    """Seed 003: 0.5 Dice + 0.25 Focal(alpha 0.25, gamma 2) + 0.25 weighted IoU (soft targets).
    Dice and IoU over the whole batch: per crop, a crop without weld would score 1 unless every
    pixel were exactly 0, and would drown the crops that hold the weld."""
    eps = 1e-6
    dims = (0, 1, 2, 3)
    inter = (p * t).sum(dims)
    dice = 1 - (2 * inter + 1) / (p.sum(dims) + t.sum(dims) + 1)
    pc = p.clamp(eps, 1 - eps)
    pt = t * pc + (1 - t) * (1 - pc)
    alpha = t * 0.25 + (1 - t) * 0.75
    focal = (-alpha * (1 - pt) ** 2 * torch.log(pt)).mean()
    # Weighted IoU: pixels at the weld's boundary (where the target changes) count five times.
    w = 1 + 4 * torch.abs(torch.nn.functional.avg_pool2d(t, 7, 1, 3) - t)
    wiou = 1 - ((w * p * t).sum(dims) + 1) / ((w * (p + t - p * t)).sum(dims) + 1)
    return (0.5 * dice + 0.25 * focal + 0.25 * wiou).mean()


def predict(model, image):
    """The full-size probability map, as the C++ inference makes it."""
    x, (w, h) = preprocess.network_input(image)
    with torch.no_grad():
        prob = model(torch.from_numpy(x)).numpy()[0, 0, :h, :w]
    H, W = image.shape[:2]
    return cv2.resize(prob, (W, H), interpolation=cv2.INTER_LINEAR), prob


def metrics(model, folder):
    """Per frame and pooled: weld IoU, background IoU, mIoU (mean of the two, as seed 003),
    pixel accuracy per class and its mean (MPA), precision and recall of the weld."""
    rows = []
    tot = np.zeros(4)  # tp, fp, fn, tn
    for path in sorted(glob.glob(os.path.join(folder, "*_labels.png"))):
        name = os.path.basename(path)[:-len("_labels.png")]
        image = cv2.imread(os.path.join(folder, name + ".png"), cv2.IMREAD_UNCHANGED)
        truth = cv2.imread(path, cv2.IMREAD_UNCHANGED) == 1
        prob, _ = predict(model, image)
        pred = prob >= 0.5
        c = np.array([(pred & truth).sum(), (pred & ~truth).sum(), (~pred & truth).sum(), (~pred & ~truth).sum()],
                     dtype=np.float64)
        tot += c
        rows.append({"name": name, **summary(c)})
    return {"pooled": summary(tot), "frames": rows}


def summary(c):
    tp, fp, fn, tn = c
    iou_w = tp / max(1, tp + fp + fn)
    iou_b = tn / max(1, tn + fp + fn)
    acc_w = tp / max(1, tp + fn)
    acc_b = tn / max(1, tn + fp)
    return {"weld_iou": iou_w, "background_iou": iou_b, "miou": 0.5 * (iou_w + iou_b), "weld_pixel_accuracy": acc_w,
            "mpa": 0.5 * (acc_w + acc_b), "precision": tp / max(1, tp + fp), "recall": acc_w}


def reference(model, image_path, out_path):
    """The network's output on a bundled image at a grid of pixels, for the C++/Python equality test."""
    image = cv2.imread(image_path, cv2.IMREAD_UNCHANGED)
    x, (w, h) = preprocess.network_input(image)
    with torch.no_grad():
        prob = model(torch.from_numpy(x)).numpy()[0, 0]
    H16, W16 = prob.shape
    pts = [(u, v) for v in range(0, h, 12) for u in range(0, w, 12)]
    ys, xs = np.nonzero(prob[:h, :w] > 0.05)
    for k in range(0, len(xs), max(1, len(xs) // 300)):
        pts.append((int(xs[k]), int(ys[k])))
    entry = {"image": os.path.relpath(image_path, out_path)}
    options = image_path[:-len(".png")] + "_options.json"
    if os.path.exists(options):  # a rendered frame: the C++ test renders it again from its options
        with open(options) as f:
            entry = {"render": json.load(f)}
    return {**entry, "input_size": [W16, H16], "scaled_size": [w, h],
            "input_sum": float(x.astype(np.float64).sum()),
            "samples": [[u, v, float(prob[v, u])] for u, v in pts]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--iterations", type=int, default=1200)
    ap.add_argument("--batch", type=int, default=8)
    ap.add_argument("--channels", type=int, default=6)
    ap.add_argument("--seed", type=int, default=19)
    ap.add_argument("--reference-images", nargs="*", default=[])
    ap.add_argument("--init", help="start from these weights (a .pt state dict from an earlier run)")
    ap.add_argument("--max-lr", type=float, default=3e-3)
    a = ap.parse_args()
    torch.set_num_threads(2)
    torch.manual_seed(a.seed)
    np.random.seed(a.seed)
    rng = random.Random(a.seed)
    train = load(os.path.join(a.data, "train"))
    print(f"{len(train)} training frames", flush=True)
    model = WeldNet(a.channels)
    if a.init:
        model.load_state_dict(torch.load(a.init))
    opt = torch.optim.Adam(model.parameters(), lr=a.max_lr)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=a.max_lr, total_steps=a.iterations, pct_start=0.1)
    start = time.time()
    running = None
    for it in range(a.iterations):
        xs, ts = [], []
        for _ in range(a.batch):
            _, image, weld = train[rng.randrange(len(train))]
            x, t = augment(rng, *crop(rng, image, weld))
            xs.append(x)
            ts.append(t)
        x = torch.from_numpy(np.stack(xs)[:, None])
        t = torch.from_numpy(np.stack(ts)[:, None])
        model.train()
        loss = loss_fn(model(x), t)
        opt.zero_grad()
        loss.backward()
        opt.step()
        sched.step()
        running = loss.item() if running is None else 0.98 * running + 0.02 * loss.item()
        if it % 25 == 0 or it == a.iterations - 1:
            print(f"iteration {it}: loss {running:.4f} ({time.time() - start:.0f} s)", flush=True)
    model.eval()
    os.makedirs(a.out, exist_ok=True)
    torch.save(model.state_dict(), os.path.join(a.out, "weld_unet.pt"))
    onnx_path = os.path.join(a.out, "weld_unet.onnx")
    export_onnx(model, onnx_path)
    val = metrics(model, os.path.join(a.data, "validation"))
    print(json.dumps(val["pooled"], indent=1), flush=True)
    try:
        commit = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True,
                                cwd=os.path.dirname(os.path.abspath(__file__))).stdout.strip()
    except OSError:
        commit = ""
    with open(os.path.join(a.data, "validation", "validation.json")) as f:
        val_frames = json.load(f)["frames"]
    provenance = {
        "model": "weld_unet.onnx",
        "sha256": hashlib.sha256(open(onnx_path, "rb").read()).hexdigest(),
        "script_commit": commit,
        "command": "tools/segmentation/train.py --iterations %d --batch %d --channels %d --seed %d --max-lr %g%s" % (
            a.iterations, a.batch, a.channels, a.seed, a.max_lr, " --init " + a.init if a.init else ""),
        "training_frames": len(train),
        "training_seeds": "1-%d per shape family (render_data.py --split train)" % (len(train) // 5),
        "validation_seeds": "1000000 up (render_data.py --split validation)",
        "input": {"area": preprocess.AREA, "multiple": preprocess.MULTIPLE, "scale": "x / 255",
                  "threshold": 0.5},
        "training_seconds": round(time.time() - start),
        "validation": val["pooled"],
        "validation_frames": val["frames"],
    }
    if a.init:  # the run it continues, as that run described itself
        earlier = os.path.join(os.path.dirname(a.init), "weld_unet.json")
        if os.path.exists(earlier):
            with open(earlier) as f:
                prev = json.load(f)
            prev.pop("validation_frames", None)
            provenance["continues"] = prev
    with open(os.path.join(a.out, "weld_unet.json"), "w") as f:
        json.dump(provenance, f, indent=1)
    with open(os.path.join(a.out, "weld_validation_frames.json"), "w") as f:
        json.dump({"frames": val_frames}, f, indent=1, sort_keys=True)
    refs = [reference(model, p, a.out) for p in a.reference_images]
    with open(os.path.join(a.out, "weld_unet_reference.json"), "w") as f:
        json.dump({"model": "weld_unet.onnx", "references": refs}, f)


if __name__ == "__main__":
    main()
