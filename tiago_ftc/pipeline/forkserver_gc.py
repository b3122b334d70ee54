"""Imported first by the fork server (:data:`~tiago_ftc.pipeline.forkserver.PRELOAD`): tunes
its garbage collector before its imports, for them and for every worker it forks."""

from tiago_ftc.pipeline.forkserver import tune_gc

tune_gc()
