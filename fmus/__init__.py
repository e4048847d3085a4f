"""FMI 2.0 co-simulation FMUs: thin pythonfmu slaves over :mod:`plant` and :mod:`controllers`.

``python -m fmus --out DIR`` builds all of them (:mod:`fmus.build`). This package
ships inside every FMU, so importing it must stay cheap.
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
