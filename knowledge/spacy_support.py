"""spaCy, imported without torch: import this module before any ``spacy`` import.

spaCy's thinc imports torch when it can, only to offer torch-backed layers; the English pipeline
errand uses runs on numpy and never touches them. Importing torch costs about 2.2 s of the
parser's 3 s budget, so while spaCy loads ``import torch`` is made to fail (thinc then records
that it has no torch), and is restored at once: the CNN detector imports torch as usual later.
A process that already has torch (a mission, which loaded the CNN first) imports spaCy normally.
"""

from __future__ import annotations

import sys


def _import_spacy_without_torch() -> None:
    if "thinc" in sys.modules or "torch" in sys.modules:
        return
    sys.modules["torch"] = None  # type: ignore[assignment]  # `import torch` now raises ImportError
    try:
        import spacy  # noqa: F401
        import thinc.api  # noqa: F401
    finally:
        del sys.modules["torch"]


_import_spacy_without_torch()
