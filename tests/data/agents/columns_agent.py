"""A test agent (tests/agent/external_run_test.cpp): always north, two declared columns, of which it
records one (the epoch's square) and leaves the other empty; it records 7 detections."""
import json
import sys

epoch = 0
for line in sys.stdin:
    m = json.loads(line)
    if m["type"] == "hello":
        print(json.dumps({"protocol": 1, "columns": ["epoch_squared", "never"]}), flush=True)
    elif m["type"] == "reset":
        epoch = m["epoch"]
        print('{"action":0}', flush=True)
    elif m["type"] == "step":
        if m["terminated"] or m["truncated"]:
            print(json.dumps({"record": {"epoch_squared": epoch * epoch, "detections": 7, "never": None}}), flush=True)
        else:
            print('{"action":0}', flush=True)
    elif m["type"] == "bye":
        break
