"""The project's co-simulation FMUs, each wrapping :mod:`plant` and :mod:`controllers`, in two builds:

- FMI 2.0 FMUs that run the library's Python, thin pythonfmu slaves (``python -m fmus --out DIR``,
  :mod:`fmus.build`);
- native FMUs, FMI 2.0 or 3.0, that run the library's compiled C with no Python in the host, with
  binaries for Linux (x86_64, aarch64), Windows (x86_64) and macOS (arm64) in one FMU
  (``cosim build --native [--fmi 3] [--platforms all]``, :mod:`fmus.native`).

This package ships inside every Python FMU, so importing it must stay cheap.
"""

#: FMU name (modelIdentifier and file name ``<name>.fmu``) -> slave script in this folder.
FMUS = {
    "Plant": "plant_fmu.py",
    "Reference": "reference_fmu.py",
    "CFC": "cfc_fmu.py",
    "ForceControl": "forcecontrol_fmu.py",
    "DSC": "dsc_fmu.py",
    "AdaptiveDSC": "adaptivedsc_fmu.py",
    "DSCMuscle": "dscmuscle_fmu.py",
    "CFCMuscles": "cfcmuscles_fmu.py",
    "DSCMuscles": "dscmuscles_fmu.py",
}

__all__ = ["FMUS"]
