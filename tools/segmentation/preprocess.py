"""The network's input, exactly as algorithms/vision/weld_segmenter.cpp makes it (a test
compares the two): grey 8-bit, scaled by s = min(1, sqrt(AREA / (w h))) with INTER_AREA
to round(w s) x round(h s), padded on the right and bottom to multiples of 16 by repeating the last row and column (a
zero border would be an edge the network never saw in training),
divided by 255."""
import math

import cv2
import numpy as np

AREA = 768 * 480
MULTIPLE = 16


def grey8(image):
    if image.ndim == 3:
        image = cv2.cvtColor(image, cv2.COLOR_BGR2GRAY)
    if image.dtype == np.uint16:
        image = (image.astype(np.float32) / 257.0 + 0.5).astype(np.uint8)
    return image


def scaled_size(w, h):
    s = min(1.0, math.sqrt(AREA / float(w * h)))
    # floor(x + 0.5), as std::lround in the C++ (Python's round() rounds half to even)
    return max(1, int(math.floor(w * s + 0.5))), max(1, int(math.floor(h * s + 0.5)))


def scale(image, interpolation=cv2.INTER_AREA):
    h, w = image.shape[:2]
    sw, sh = scaled_size(w, h)
    if (sw, sh) == (w, h):
        return image.copy()
    return cv2.resize(image, (sw, sh), interpolation=interpolation)


def pad(image):
    h, w = image.shape[:2]
    ph, pw = -h % MULTIPLE, -w % MULTIPLE
    return cv2.copyMakeBorder(image, 0, ph, 0, pw, cv2.BORDER_REPLICATE)


def network_input(image):
    """float32 (1, 1, H16, W16) and the scaled size (w, h)."""
    g = scale(grey8(image))
    h, w = g.shape
    x = pad(g).astype(np.float32) / 255.0
    return x[None, None], (w, h)
