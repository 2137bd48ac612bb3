"""OpenPOST from Python: load a deck, change its inputs, fly, search, disperse, plot.

    import openpost
    deck = openpost.Deck.load("examples/nesc_case6_sphere_drop.deck")
    deck.set("ALTITO", 25000.0)          # deck units, event 1
    result = deck.run()
    result.trajectory.plot(x="TIME", y="ALTITO")

The guide is docs/python.md. The compiled core (openpost._openpost) is imported on first use, so
the plotting, report and export modules work on an output folder without it.
"""

from __future__ import annotations

__all__ = ["Deck", "DeckError", "Diagnostic", "Result", "load_result", "variables", "inputs", "plot", "report", "export"]


def __getattr__(name: str):
    """The public names, imported on first use."""
    if name in ("Deck", "DeckError", "Diagnostic", "variables", "inputs"):
        from . import deck

        return getattr(deck, name)
    if name in ("Result", "load_result"):
        from . import result

        return result.Result if name == "Result" else result.load
    if name in ("plot", "report", "export"):
        import importlib

        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module 'openpost' has no attribute '{name}'")
