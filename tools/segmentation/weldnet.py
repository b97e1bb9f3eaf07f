"""The weld segmentation network (issue 19): a small U-Net sized for one CPU core.

Seed 003 uses a VGG16 encoder with attention in the skip connections; that is far
beyond a 150 ms budget on one core at 1920 x 1200. This one keeps the U-Net's shape
(four poolings, skip connections) with few channels, and a light spatial
attention gate on each skip connection (seed 003's DAM, reduced to its spatial half).
"""
import torch
import torch.nn as nn


def block(cin, cout):
    return nn.Sequential(
        nn.Conv2d(cin, cout, 3, padding=1, bias=False), nn.BatchNorm2d(cout), nn.ReLU(inplace=True),
        nn.Conv2d(cout, cout, 3, padding=1, bias=False), nn.BatchNorm2d(cout), nn.ReLU(inplace=True))


class Gate(nn.Module):
    """Spatial attention on a skip connection: the decoder's feature decides where the encoder's detail counts."""

    def __init__(self, c):
        super().__init__()
        self.g = nn.Sequential(nn.Conv2d(2 * c, 1, 1), nn.Sigmoid())

    def forward(self, skip, up):
        return skip * self.g(torch.cat([skip, up], 1))


class WeldNet(nn.Module):
    def __init__(self, c=8):
        super().__init__()
        ch = [c, 2 * c, 4 * c, 8 * c, 16 * c]
        self.enc = nn.ModuleList([block(1, ch[0])] + [block(ch[i], ch[i + 1]) for i in range(4)])
        self.pool = nn.MaxPool2d(2)
        self.up = nn.ModuleList([nn.ConvTranspose2d(ch[i + 1], ch[i], 2, stride=2) for i in range(4)])
        self.gate = nn.ModuleList([Gate(ch[i]) for i in range(4)])
        self.dec = nn.ModuleList([block(2 * ch[i], ch[i]) for i in range(4)])
        self.head = nn.Conv2d(ch[0], 1, 1)

    def forward(self, x):
        skips = []
        for i in range(4):
            x = self.enc[i](x)
            skips.append(x)
            x = self.pool(x)
        x = self.enc[4](x)
        for i in reversed(range(4)):
            u = self.up[i](x)
            x = self.dec[i](torch.cat([self.gate[i](skips[i], u), u], 1))
        return torch.sigmoid(self.head(x))


def export_onnx(model, path, example_hw=(320, 512)):
    """ONNX for OpenCV DNN 4.6: dynamic height and width (multiples of 16), opset 11,
    and no Identity nodes (torch's exporter shares equal initialisers through
    Identity, which OpenCV 4.6's importer cannot read)."""
    import io
    import onnx
    model = model.eval()
    buf = io.BytesIO()
    x = torch.zeros(1, 1, *example_hw)
    torch.onnx.export(model, x, buf, opset_version=11, input_names=["image"], output_names=["prob"],
                      dynamic_axes={"image": {2: "h", 3: "w"}, "prob": {2: "h", 3: "w"}})
    m = onnx.load_from_string(buf.getvalue())
    inits = {i.name: i for i in m.graph.initializer}
    keep = []
    for n in m.graph.node:
        if n.op_type == "Identity" and n.input[0] in inits:
            t = onnx.TensorProto()
            t.CopyFrom(inits[n.input[0]])
            t.name = n.output[0]
            m.graph.initializer.append(t)
        else:
            keep.append(n)
    del m.graph.node[:]
    m.graph.node.extend(keep)
    onnx.checker.check_model(m)
    onnx.save(m, path)
