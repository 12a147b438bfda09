"""The crop classifier network: four conv blocks, global average pooling, one linear layer.

    net = CropNet(num_classes=65, widths=(24, 48, 96, 128))
    logits = net(images)          # images: (N, 3, S, S) float, see ``normalise``

Each block is conv 3x3 (no bias), batch norm, ReLU, 2x2 max pool, so any input side that is a
multiple of 16 works; global pooling makes the head independent of it. About 170 k parameters
with the default widths (0.35 MB stored as float16).
"""

from __future__ import annotations

import torch
from torch import nn

DEFAULT_WIDTHS = (24, 48, 96, 128)
_MEAN = 0.5
_SPREAD = 0.25


def normalise(images_uint8: torch.Tensor) -> torch.Tensor:
    """(N, S, S, 3) uint8 RGB -> (N, 3, S, S) float32 roughly in -2..2."""
    x = images_uint8.permute(0, 3, 1, 2).to(torch.float32) / 255.0
    return (x - _MEAN) / _SPREAD


class CropNet(nn.Module):
    def __init__(self, *, num_classes: int, widths: tuple[int, ...] = DEFAULT_WIDTHS,
                 dropout: float = 0.2) -> None:
        super().__init__()
        if num_classes < 2:
            raise ValueError(f"num_classes must be at least 2, got {num_classes}")
        if not widths or min(widths) < 1:
            raise ValueError(f"widths must be positive channel counts, got {widths}")
        layers: list[nn.Module] = []
        channels = 3
        for width in widths:
            layers += [
                nn.Conv2d(channels, width, kernel_size=3, padding=1, bias=False),
                nn.BatchNorm2d(width),
                nn.ReLU(inplace=True),
                nn.MaxPool2d(2),
            ]
            channels = width
        self.features = nn.Sequential(*layers)
        self.pool = nn.AdaptiveAvgPool2d(1)
        self.dropout = nn.Dropout(dropout)
        self.classifier = nn.Linear(channels, num_classes)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        x = self.pool(self.features(x)).flatten(1)
        return self.classifier(self.dropout(x))
