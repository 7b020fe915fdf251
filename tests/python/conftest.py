import os

from hypothesis import settings

# CI runs the property-based tests on hypothesis' fixed example sequence, so that a run is
# repeatable; elsewhere they explore new examples each time.
settings.register_profile("ci", derandomize=True)
if os.environ.get("CI"):
    settings.load_profile("ci")
