"""The built wheel runs a tile on its own (issue 20, point 5).

The library's data (crop templates, crop registry, classifier weights) must ship inside the
package: this builds the wheel, installs it with ``--no-deps`` into a fresh virtual
environment whose dependencies come from the development environment through a ``.pth``
file (so the repository is *not* on the path), and runs one tile of a small synthetic
region through ``python -m assets.run_region`` from a folder outside the repository.
"""

import os
import shutil
import site
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def _run(cmd, **kw):
    p = subprocess.run(cmd, capture_output=True, text=True, **kw)
    assert p.returncode == 0, f"{cmd} failed ({p.returncode}):\n{p.stdout[-4000:]}\n{p.stderr[-4000:]}"
    return p


def test_wheel_runs_one_tile_outside_the_repository(tmp_path):
    src = tmp_path / "src"  # a copy: setuptools writes build/ and *.egg-info next to the sources
    for f in ("pyproject.toml", "README.md"):
        src.mkdir(exist_ok=True)
        shutil.copy2(REPO / f, src / f)
    for d in ("farm_pipeline", "assets", "resources"):
        shutil.copytree(REPO / d, src / d, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    wheels = tmp_path / "wheels"
    _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w", str(wheels),
          str(src)], cwd=tmp_path)
    (whl,) = wheels.glob("farm_scene-*.whl")
    names = set(zipfile.ZipFile(whl).namelist())
    for f in ("farm_pipeline/data/templates/crops.yaml", "farm_pipeline/data/templates/corn.png",
              "farm_pipeline/data/models/region_classifier.pt"):
        assert f in names, f"{f} missing from the wheel"

    venv = tmp_path / "venv"
    _run([sys.executable, "-m", "venv", "--without-pip", str(venv)])
    py = venv / "bin" / "python"
    ver = f"python{sys.version_info.major}.{sys.version_info.minor}"
    sp = venv / "lib" / ver / "site-packages"
    deps = [p for p in site.getsitepackages() if Path(p).is_dir()]
    (sp / "_farm_scene_deps.pth").write_text("\n".join(deps) + "\n")
    _run([sys.executable, "-m", "pip", "--python", str(py), "install", "--no-deps", "-q", str(whl)])

    work = tmp_path / "work"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "FARM_REGIONS", "FARM_ARTIFACT_ROOT")}
    env.update(DAGSTER_HOME=str(work / "dagster_home"), FARM_ARTIFACT_ROOT=str(work / "artifacts"),
               XDG_CACHE_HOME=str(work / "cache"), EGL_PLATFORM=os.environ.get("EGL_PLATFORM", "surfaceless"))
    (work / "dagster_home").mkdir()
    p = _run([str(py), "-c", "import farm_pipeline, assets; print(farm_pipeline.__file__); print(assets.__file__)"],
             cwd=work, env=env)
    assert all(str(REPO) not in line for line in p.stdout.splitlines()), p.stdout
    _run([str(py), "-c", "from farm_pipeline.synth.farm import write_synthetic_region as w; "
          "w('region', name='tiny', seed=11, size_m=192, pixel_size=1.0, tile_size_m=96, halo_m=12)"],
         cwd=work, env=env)
    p = _run([str(py), "-m", "assets.run_region", "region/region.yaml", "--tiles", "tiny__c000_r000"],
             cwd=work, env=env, timeout=900)
    assert "ok (" in p.stdout, p.stdout
    assert (work / "artifacts" / "tile_scene" / "tiny__c000_r000" / "index.json").is_file()
