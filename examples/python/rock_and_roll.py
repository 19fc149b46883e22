"""Rock and roll of the 70-ton boxcar on 39-ft staggered jointed rail: peak carbody
roll against speed. Run from the repository root after `make`:
    PYTHONPATH=build/python /usr/bin/python3 examples/python/rock_and_roll.py
"""
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import frate

deck = frate.read_deck("examples/fradx1.nml")
rows = frate.sweep(deck, {
    "set": {"DEBUG": False},
    "track": {"joints": "staggered", "rail_length_ft": 39.0},
    "variables": {"speed_mph": "8:30:0.5"},
    "metric": [{"channel": "3.4", "stats": ["peak"]}],   # carbody roll, deg
})
ok = [r for r in rows if r["status"] == "ok"]
plt.plot([r["speed_mph"] for r in ok], [r["peak(3.4)"] for r in ok], "o-")
plt.xlabel("speed, mph"); plt.ylabel("peak carbody roll, deg"); plt.grid(True)
plt.title("FRATX1 70-ton boxcar on 39-ft staggered jointed rail")
plt.savefig("rock_and_roll.png", dpi=120)
print("wrote rock_and_roll.png;", max(ok, key=lambda r: r["peak(3.4)"]))
