"""Studies of many runs (on Dask): each writes its table, figure and data into one folder."""
