"""Imported last by the fork server (:data:`~tiago_ftc.pipeline.forkserver.PRELOAD`): tunes
its garbage collector and freezes what its imports created, for every worker it forks."""

from tiago_ftc.pipeline.forkserver import tune_gc

tune_gc(freeze=True)
