# Random search on the imitate Problem through `imitate evaluate` (standard library only).
import json, random, subprocess, sys
imitate = sys.argv[1] if len(sys.argv) > 1 else "build/release/experiments/imitate"
subprocess.run([imitate, "problem", "--start-index", "15", "--out", "problem.json"], check=True, stdout=subprocess.DEVNULL)
p = json.load(open("problem.json"))["parameters"]
ev = subprocess.Popen([imitate, "evaluate", "--problem", "problem.json"], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
best, best_r = p["initial"], -float("inf")
for i in range(300):
    x = [b + random.gauss(0, 0.1) for b in best] if i else best
    ev.stdin.write(json.dumps({"id": i, "params": x}) + "\n"); ev.stdin.flush()
    r = json.loads(ev.stdout.readline())
    if r["reward"] > best_r: best, best_r = x, r["reward"]
    if r["success"]: print("success at vector", i, "reward", r["reward"]); break
print("best reward", best_r)
