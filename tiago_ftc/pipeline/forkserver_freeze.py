"""Imported last by the fork server (:data:`~tiago_ftc.pipeline.forkserver.PRELOAD`): moves
what its imports created out of the collector's reach (``gc.freeze``), so that its workers'
collections neither walk nor copy, page by page, the modules they inherited."""

import gc

gc.freeze()
