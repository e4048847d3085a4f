"""The cosim API with a changed wiring: the central DSC at 100 Hz instead of 200 Hz, fed the
plant's true outputs (no sensors), compared with the stock loop.

usage: python examples/changed_wiring.py [STOP_TIME]
"""

import sys

import cosim
from cosim.system import Connection, loop_system

stop = float(sys.argv[1]) if len(sys.argv) > 1 else 3.0
system = loop_system("dsc", layout="bank")
system.component("dsc").step = 10e-3  # the central controller at 100 Hz
system.component("reference").step = 10e-3
system.connections = [
    Connection(c.start_element, c.start_connector.replace("_m[", "["), c.end_element, c.end_connector) if c.end_element == "dsc" else c for c in system.connections
]  # the central controller reads the true pose and forces instead of the measured ones
changed = cosim.run(system, "low", stop_time=stop)
stock = cosim.run("dsc", "low", stop_time=stop, layout="bank")
print(f"stock DSC loop (200 Hz):   mean error {stock.metrics['mean_error']:.5f} rad")
print(f"central DSC at 100 Hz:     mean error {changed.metrics['mean_error']:.5f} rad")
