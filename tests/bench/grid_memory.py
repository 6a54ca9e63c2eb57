# Peak resident memory of the real server running two 16 M-cell 2D plans at once (a wall: no
# path, half of each grid searched) under a memory budget: python3 tests/bench/grid_memory.py MB
# [SERVER]. With a budget that holds both they run side by side; with a smaller one the second
# waits for the first grid's memory (issue 19).
import json, subprocess, sys, threading, time, urllib.request, tempfile, re
mb = sys.argv[1]
server = sys.argv[2] if len(sys.argv) > 2 else "build/bin/cspace-server"
d = tempfile.mkdtemp()
p = subprocess.Popen([server, "--port", "18556", "--data-dir", d + "/data",
                      "--no-access-log", "--no-demo-scene", "--memory-mb", mb], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
p.stdout.readline()
sq = {"outer": [[-0.25, -0.25], [0.25, -0.25], [0.25, 0.25], [-0.25, 0.25]]}
wall = {"outer": [[2000, -10], [2001, -10], [2001, 4010], [2000, 4010]]}
body = json.dumps({"obstacles": [wall], "robot": sq, "start": [10, 10], "goal": [3990, 10], "resolution": 1,
                   "bounds": {"min": [0, 0], "max": [4000, 4000]}}).encode()
out = {}
def run(k):
    t0 = time.time()
    r = urllib.request.urlopen(urllib.request.Request("http://127.0.0.1:18556/v1/plan/2d", data=body,
                               headers={"Content-Type": "application/json"}), timeout=600)
    out[k] = (r.status, json.loads(r.read())["status"], round(time.time() - t0, 1))
t0 = time.time()
ts = [threading.Thread(target=run, args=(k,)) for k in (0, 1)]
for t in ts: t.start()
for t in ts: t.join()
hwm = re.search(r"VmHWM:\s+(\d+)", open(f"/proc/{p.pid}/status").read()).group(1)
print(f"--memory-mb {mb}: answers {out}, wall {time.time()-t0:.1f} s, peak RSS {int(hwm)//1024} MB")
p.terminate()
