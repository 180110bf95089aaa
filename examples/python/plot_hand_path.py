"""The hand path of the DS alone and of the adapted solution: solves one problem with a method
(default cmaes), then plots both tool-point paths, in the x-z plane and in 3-D, with the scene's
obstacles, to a PNG.

    PYTHONPATH=build/release/python python3 examples/python/plot_hand_path.py --out hand.png

matplotlib is optional: without it the script prints the numbers it would have plotted (the
start and end of each path, its min clearance) and writes no figure.
"""

import argparse

import numpy as np

import imitate

try:
    import matplotlib
except ImportError:  # optional: the numbers are printed all the same
    matplotlib = None


def rpy_matrix(rpy):
    """The scene's rotation: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


def box_edges(obstacle):
    """The 12 edges of a box obstacle of scene.resolved(), each a (2, 3) array [m]."""
    half = 0.5 * np.asarray(obstacle["size"])
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    corners = np.asarray(obstacle["center"]) + (signs * half) @ rpy_matrix(obstacle["rpy"]).T
    return [corners[[i, j]] for i in range(8) for j in range(i + 1, 8)
            if np.sum(signs[i] != signs[j]) == 1]


def obstacles_to_draw(scene_dict):
    """The obstacles worth drawing: all but the table (a 2 m slab that would fill the plot)."""
    return [o for o in scene_dict["obstacles"] if o["name"] != "table"]


def describe(name, rollout):
    hand = rollout.hand
    return ("%-8s start (%.3f, %.3f, %.3f) m, end (%.3f, %.3f, %.3f) m, min clearance %.3f mm, "
            "collided %s, success %s" % ((name + ":",) + tuple(hand[0]) + tuple(hand[-1]) +
                                        (1000.0 * rollout.min_clearance,
                                         "yes" if rollout.collided else "no",
                                         "yes" if rollout.success else "no")))


def plot(out, title, paths, scene_dict):
    """Writes the figure: x-z plane on the left, 3-D on the right. paths: (label, (N+1, 3))."""
    matplotlib.use("Agg")  # files only, no display
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(12, 5.5))
    xz = fig.add_subplot(1, 2, 1)
    xyz = fig.add_subplot(1, 2, 2, projection="3d")
    for obstacle in obstacles_to_draw(scene_dict):
        centre = obstacle["center"]
        if obstacle["type"] == "box":
            for edge in box_edges(obstacle):
                xz.plot(edge[:, 0], edge[:, 2], color="0.5", linewidth=0.8)
                xyz.plot(edge[:, 0], edge[:, 1], edge[:, 2], color="0.5", linewidth=0.8)
        xz.plot(centre[0], centre[2], "x", color="0.3")
        xz.annotate(obstacle["name"], (centre[0], centre[2]), textcoords="offset points",
                    xytext=(4, 4), fontsize=8, color="0.3")
        xyz.scatter([centre[0]], [centre[1]], [centre[2]], marker="x", color="0.3")
    target = scene_dict["target"]
    xz.plot(target[0], target[2], "*", color="tab:green", markersize=10, label="target")
    xyz.scatter([target[0]], [target[1]], [target[2]], marker="*", color="tab:green", s=80)
    for (label, hand), colour in zip(paths, ["tab:red", "tab:blue"]):
        xz.plot(hand[:, 0], hand[:, 2], color=colour, label=label)
        xz.plot(hand[0, 0], hand[0, 2], "o", color=colour)
        xyz.plot(hand[:, 0], hand[:, 1], hand[:, 2], color=colour, label=label)
    xz.set_xlabel("x [m]")
    xz.set_ylabel("z [m]")
    xz.set_aspect("equal", adjustable="datalim")
    xz.set_title("x-z plane (o: start)")
    xz.legend(fontsize=8)
    xyz.set_xlabel("x [m]")
    xyz.set_ylabel("y [m]")
    xyz.set_zlabel("z [m]")
    xyz.set_title("3-D")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scene", default="paper",
                        help="a built-in scene (paper, panda) or a scene YAML (default: paper)")
    parser.add_argument("--start", type=int, default=1,
                        help="1-based start index on the scene's start line (default: 1)")
    parser.add_argument("--method", default="cmaes",
                        help="a method of imitate.methods() (default: cmaes)")
    parser.add_argument("--budget", type=int, default=2000, help="trials (default: 2000)")
    parser.add_argument("--seed", type=int, default=1, help="the method's seed (default: 1)")
    parser.add_argument("--out", default="hand_path.png", help="the PNG (default: hand_path.png)")
    args = parser.parse_args()

    problem = imitate.Problem(scene=args.scene, start=args.start)
    ds = problem.evaluate(problem.initial_parameters)  # the model's own means: no adaptation
    summary = imitate.solve(problem, args.method, budget=args.budget, seed=args.seed)
    adapted = summary.rollout  # the successful rollout, or the best one
    print("%s on scene %s, start %d: %s after %d trials (%d rollouts)" %
          (summary.method, args.scene, args.start, summary.status, summary.trials,
           summary.rollouts))
    print(describe("DS", ds))
    print(describe(args.method, adapted))
    scene_dict = problem.scene.resolved()
    for obstacle in obstacles_to_draw(scene_dict):
        print("obstacle %s (%s): centre (%.3f, %.3f, %.3f) m" %
              ((obstacle["name"], obstacle["type"]) + tuple(obstacle["center"])))
    print("target: (%.3f, %.3f, %.3f) m" % tuple(scene_dict["target"]))

    if matplotlib is None:
        print("matplotlib not installed: no figure")
        return
    label = "%s (%s)" % (args.method, "success" if adapted.success else "best, no success")
    plot(args.out, "Hand path, scene %s, start %d" % (args.scene, args.start),
         [("DS alone", ds.hand), (label, adapted.hand)], scene_dict)
    print("wrote %s" % args.out)


if __name__ == "__main__":
    main()
