"""Test-wide settings: compiled models go to a temporary cache, never the user's."""

import os
import tempfile

import pytest


@pytest.fixture(autouse=True, scope="session")
def _private_cache():
    if os.environ.get("POWERBOND_CACHE_DIR"):
        yield
        return
    with tempfile.TemporaryDirectory(prefix="powerbond-cache-") as directory:
        os.environ["POWERBOND_CACHE_DIR"] = directory
        yield
        del os.environ["POWERBOND_CACHE_DIR"]
