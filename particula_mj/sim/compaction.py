"""Shaking and pressing (issue 4): placeholder until the dense-pack protocol lands."""

from __future__ import annotations


class Shaker:
    @staticmethod
    def attach(mjs, shaking, pop, opts):
        raise NotImplementedError("shaking is not implemented yet")


def shake_until_plateau(sim, shaker, shaking, progress):
    raise NotImplementedError("shaking is not implemented yet")


def press(sim, lid, progress):
    raise NotImplementedError("the lid is not implemented yet")
