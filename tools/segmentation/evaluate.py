"""Scores saved weights (train.py's weld_unet.pt) again without training: the validation metrics and the
reference outputs, written into OUT as train.py writes them (weld_unet.json is updated in place).

    /usr/bin/python3 tools/segmentation/evaluate.py --data DIR --weights W.pt --out resources/models \
        --reference-images IMAGE...

Used when the preprocessing changes (preprocess.py) and the weights stay."""
import argparse
import json
import os

import torch

import train
from weldnet import WeldNet, export_onnx


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", required=True)
    ap.add_argument("--weights", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--channels", type=int, default=6)
    ap.add_argument("--reference-images", nargs="*", default=[])
    a = ap.parse_args()
    torch.set_num_threads(2)
    model = WeldNet(a.channels)
    model.load_state_dict(torch.load(a.weights))
    model.eval()
    onnx_path = os.path.join(a.out, "weld_unet.onnx")
    export_onnx(model, onnx_path)
    val = train.metrics(model, os.path.join(a.data, "validation"))
    print(json.dumps(val["pooled"], indent=1), flush=True)
    path = os.path.join(a.out, "weld_unet.json")
    with open(path) as f:
        prov = json.load(f)
    prov["validation"] = val["pooled"]
    prov["validation_frames"] = val["frames"]
    prov["evaluated_by"] = "tools/segmentation/evaluate.py (after a change of preprocess.py)"
    with open(path, "w") as f:
        json.dump(prov, f, indent=1)
    refs = [train.reference(model, p, a.out) for p in a.reference_images]
    with open(os.path.join(a.out, "weld_unet_reference.json"), "w") as f:
        json.dump({"model": "weld_unet.onnx", "references": refs}, f)


if __name__ == "__main__":
    main()
