#!/usr/bin/env python3
"""Open3D as a second peer of our benchmarks (issue 3), on the same points.

Times Open3D's nearest equivalents of the rows of bench_stages (the simulated
2.6 M-point T-joint, `simulate tjoint --seed 1 --spacing-mm 0.09`) and
bench_segmentation (the same scan voxelised at 1 mm), configured as Open3D's
documentation shows for our parameters, and checks that the results are
comparable: points kept, clusters, plane error against the simulator's truth,
normals and FPFH against ours. The scans (and our results, for the checks) come
from weldbench-cli and are kept in a work directory for the next run.

Prints a table (median of --repeats runs, wall and process CPU time) and, with
--json, writes the medians in Google Benchmark's JSON layout so that
tests/bench/run puts them in its table (BM_<Operation>_<Implementation>).

Open3D is a benchmark-only peer (Debian's python3-open3d, run with
/usr/bin/python3): without it the script says so and exits 0.

usage: tests/bench/open3d_peers.py [--build build/release] [--filter REGEX]
                                   [--repeats 5] [--json FILE] [--impl Open3D]
"""
import argparse
import json
import math
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

try:
    import numpy as np
    import open3d as o3d
except ImportError as e:  # a benchmark-only peer: never a failure
    print("open3d_peers: Open3D skipped: %s (install python3-open3d and run with /usr/bin/python3)" % e,
          file=sys.stderr)
    sys.exit(0)

# The parameters of our rows (bench_stages.cpp, bench_segmentation.cpp).
SOR_K, SOR_STD = 50, 1.0
ROR_RADIUS_MM, ROR_MIN = 2.5, 12
NORMALS_K = 30
CLUSTER_TOLERANCE_MM, CLUSTER_MIN = 2.0, 100
FPFH_RADIUS_FACTOR = 10.0      # r = 10 d1 (seed 002 Eq. 3), d1 of the voxelised scan
FPFH_PAPER_RADIUS_MM = 1.70    # seed 002's own value
FPFH_DOCS_MAX_NN = 100         # Open3D's registration tutorial (and seed 002's N1)
SCAN_OPTIONS = ["tjoint", "--seed", "1", "--spacing-mm", "0.09"]


def log(*a):
    print(*a, file=sys.stderr, flush=True)


def run_cli(cli, args):
    r = subprocess.run([cli] + args + ["--json", "-"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        sys.exit("open3d_peers: %s %s failed: %s" % (cli, " ".join(args), r.stderr.strip()))
    return json.loads(r.stdout)


def write_json_atomically(path, value):
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path) or ".", prefix=".tmp-")
    with os.fdopen(fd, "w") as f:
        json.dump(value, f, indent=1)
    os.replace(tmp, path)


class Scans:
    """The scans and our reference results, made once by weldbench-cli and reused
    while the CLI binary (and so the simulator and our stages) is unchanged."""

    def __init__(self, cli, work):
        self.cli, self.work = cli, work
        os.makedirs(work, exist_ok=True)
        st = os.stat(cli)
        stamp = {"cli": os.path.abspath(cli), "mtime": st.st_mtime, "size": st.st_size, "scan": SCAN_OPTIONS}
        self.meta_path = os.path.join(work, "meta.json")
        self.meta = {}
        if os.path.exists(self.meta_path):
            self.meta = json.load(open(self.meta_path))
            if self.meta.get("stamp") != stamp:
                self.meta = {}
        self.meta["stamp"] = stamp

    def path(self, name):
        return os.path.join(self.work, name)

    def _recipe(self, name, stages):
        p = self.path(name + ".recipe.json")
        write_json_atomically(p, {"version": 1, "stages": stages})
        return p

    def _filter(self, key, src, stages, out):
        """Runs our stages through the CLI once; returns its JSON (cached)."""
        if key not in self.meta or not os.path.exists(self.path(out)):
            log("open3d_peers: ours (weldbench-cli filter): %s" % key)
            self.meta[key] = run_cli(self.cli, ["filter", self.path(src), "--recipe", self._recipe(key, stages),
                                                "-o", self.path(out)])
            write_json_atomically(self.meta_path, self.meta)
        return self.meta[key]

    def scan(self):
        if "simulate" not in self.meta or not os.path.exists(self.path("scan.pcd")):
            log("open3d_peers: simulating the scan: weldbench-cli simulate %s" % " ".join(SCAN_OPTIONS))
            self.meta["simulate"] = run_cli(self.cli, ["simulate"] + SCAN_OPTIONS +
                                            ["-o", self.path("scan.pcd"), "--truth", self.path("truth.json")])
            for k in list(self.meta):  # our results belong to the old scan
                if k not in ("stamp", "simulate"):
                    del self.meta[k]
            write_json_atomically(self.meta_path, self.meta)
        return self.path("scan.pcd")

    def truth(self):
        self.scan()
        return json.load(open(self.path("truth.json")))

    def voxelised(self):
        """The scan voxelised at 1 mm with our k = 30 normals, as bench_segmentation feeds both sides."""
        self.scan()
        self._filter("voxel_normals", "scan.pcd", [{"type": "voxel_grid", "leaf_mm": 1.0},
                                                   {"type": "normals", "k": NORMALS_K}], "vox_normals.pcd")
        return self.path("vox_normals.pcd")

    def spacing_mm(self, path):
        """Mean nearest-neighbour spacing d1 (seed 002 Eq. 2) as `weldbench-cli info` reports it."""
        key = "info " + os.path.basename(path)
        if key not in self.meta:
            self.meta[key] = run_cli(self.cli, ["info", path])
            write_json_atomically(self.meta_path, self.meta)
        return float(self.meta[key]["spacing_mm"])

    def ours(self, key):
        """Our stage's result on the same points (what the Open3D result is compared with)."""
        if key == "statistical_outlier":
            return self._filter(key, "scan.pcd", [{"type": key, "k": SOR_K, "std_mul": SOR_STD}], "sor.pcd")
        if key == "radius_outlier":
            return self._filter(key, "scan.pcd", [{"type": key, "radius_mm": ROR_RADIUS_MM,
                                                   "min_neighbors": ROR_MIN}], "ror.pcd")
        if key == "normals":
            return self._filter(key, "scan.pcd", [{"type": "normals", "k": NORMALS_K}], "normals.pcd")
        if key == "euclidean_clusters":
            self.voxelised()
            return self._filter(key, "vox_normals.pcd", [{"type": key, "tolerance_mm": CLUSTER_TOLERANCE_MM,
                                                         "min_size": CLUSTER_MIN}], "clusters.pcd")
        raise KeyError(key)


def timed(fn, repeats):
    """Median wall and process CPU time (ms) of fn() over `repeats` runs, and its last result."""
    walls, cpus, result = [], [], None
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        result = fn()
        walls.append((time.perf_counter() - t0) * 1e3)
        cpus.append((time.process_time() - c0) * 1e3)
    return statistics.median(walls), statistics.median(cpus), result


def plane_error(plane, truth_planes):
    """Angle (deg) and offset (mm) to the nearest truth plane, as bench_stages' planeError."""
    p = np.asarray(plane, dtype=float)
    p = p / np.linalg.norm(p[:3])
    best_angle, best_offset = 1e9, 1e9
    for t in truth_planes:
        dot = float(np.dot(p[:3], t[:3]))
        sign = -1.0 if dot < 0 else 1.0
        angle = math.degrees(math.acos(min(1.0, abs(dot))))
        offset = abs(sign * p[3] - t[3])
        if angle < best_angle - 1.0 or (angle < best_angle + 1.0 and offset < best_offset):
            best_angle, best_offset = angle, offset
    return best_angle, best_offset


def pair_feature_bins(p1, n1, p2, n2):
    """PCL's computePairFeatures (Open3D's ComputePairFeatures is its port) for
    arrays of pairs, binned as their SPFHs are: 11 bins each of f1, f2, f3."""
    dp = p2 - p1
    f4 = np.linalg.norm(dp, axis=1)
    f4[f4 == 0] = 1.0
    a1 = np.einsum("ij,ij->i", n1, dp) / f4
    a2 = np.einsum("ij,ij->i", n2, dp) / f4
    swap = np.arccos(np.minimum(1, np.abs(a1))) > np.arccos(np.minimum(1, np.abs(a2)))
    s = swap[:, None]
    m1, m2 = np.where(s, n2, n1), np.where(s, n1, n2)
    dp = np.where(s, -dp, dp)
    f3 = np.where(swap, -a2, a1)
    v = np.cross(dp, m1)
    v /= np.maximum(np.linalg.norm(v, axis=1), 1e-300)[:, None]
    w = np.cross(m1, v)
    f2 = np.einsum("ij,ij->i", v, m2)
    f1 = np.arctan2(np.einsum("ij,ij->i", w, m2), np.einsum("ij,ij->i", m1, m2))
    b1 = np.clip(np.floor(11 * (f1 + np.pi) / (2 * np.pi)), 0, 10).astype(int)
    b2 = np.clip(np.floor(11 * (f2 + 1) * 0.5), 0, 10).astype(int)
    b3 = np.clip(np.floor(11 * (f3 + 1) * 0.5), 0, 10).astype(int)
    return b1, b2, b3


def own_spfh(pcd, radius):
    """Each point's own SPFH, which Open3D adds to its FPFH (PCL and ours leave it
    out): subtracting it gives PCL's definition, so the two can be compared."""
    pts, nrm = np.asarray(pcd.points), np.asarray(pcd.normals)
    tree = o3d.geometry.KDTreeFlann(pcd)
    spfh = np.zeros((len(pts), 33))
    chunk_i, chunk_j = [], []

    def flush():
        if not chunk_i:
            return
        i, j = np.concatenate(chunk_i), np.concatenate(chunk_j)
        b1, b2, b3 = pair_feature_bins(pts[i], nrm[i], pts[j], nrm[j])
        counts = np.bincount(i, minlength=len(pts)).astype(float)
        incr = np.where(counts > 0, 100.0 / np.maximum(counts, 1), 0)[i]
        for off, b in ((0, b1), (11, b2), (22, b3)):
            np.add.at(spfh, (i, off + b), incr)
        chunk_i.clear(), chunk_j.clear()

    pending = 0
    for q in range(len(pts)):
        _, idx, _ = tree.search_radius_vector_3d(pts[q], radius)
        idx = np.asarray(idx)
        idx = idx[idx != q]
        chunk_i.append(np.full(len(idx), q)), chunk_j.append(idx)
        pending += len(idx)
        if pending > 2000000:
            flush()
            pending = 0
    # Points of different chunks never share an index, so per-chunk counts are per-point counts.
    flush()
    return spfh


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default="build/release")
    ap.add_argument("--filter", default=".", help="regex on BM_<Operation>_<Implementation>, as --benchmark_filter")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--json", help="write the medians here in Google Benchmark's JSON layout")
    ap.add_argument("--impl", default="Open3D", help="implementation name in the rows")
    ap.add_argument("--work", default=os.path.join(tempfile.gettempdir(), "weldbench-open3d-peers"),
                    help="where the scans and our results are kept between runs")
    ap.add_argument("--no-check", action="store_true", help="skip the comparisons with ours and the truth")
    a = ap.parse_args()

    cli = os.path.join(a.build, "app", "cli", "weldbench-cli")
    if not os.access(cli, os.X_OK):
        sys.exit("open3d_peers: %s not found: build the weldbench-cli target first" % cli)
    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    o3d.utility.random.seed(1)  # segment_plane's sampling, so that runs repeat
    scans = Scans(cli, a.work)
    threads = os.environ.get("OMP_NUM_THREADS", "all (%d cores)" % len(os.sched_getaffinity(0)))
    log("open3d_peers: Open3D %s, threads %s, work directory %s" % (o3d.__version__, threads, a.work))

    rows = []

    def bench(op, impl, fn, check=None):
        name = "BM_%s_%s" % (op, impl)
        if not re.search(a.filter, name):
            return
        wall, cpu, result = timed(fn, a.repeats)
        counters = check(result) if (check and not a.no_check) else {}
        rows.append({"name": name, "run_name": name, "aggregate_name": "median", "run_type": "aggregate",
                     "repetitions": a.repeats, "real_time": wall, "cpu_time": cpu, "time_unit": "ms", **counters})
        log("%-44s wall %10.1f ms  cpu %10.1f ms  %s" % (name, wall, cpu,
                                                         " ".join("%s=%s" % kv for kv in counters.items())))

    def wanted(*ops):
        return any(re.search(a.filter, "BM_%s_%s" % (op, a.impl + s)) for op in ops for s in ("", "1000", "10000",
                                                                                               "-maxnn100"))

    impl = a.impl
    if wanted("VoxelGrid1mm", "StatisticalOutlierK50", "RadiusOutlier", "NormalsK30", "RansacPlane"):
        scan = o3d.io.read_point_cloud(scans.scan())
        truth = scans.truth()
        log("open3d_peers: scan %s, %d points" % (scans.scan(), len(scan.points)))

        bench("VoxelGrid1mm", impl, lambda: scan.voxel_down_sample(1.0), lambda r: {"voxels": len(r.points)})

        def sor_check(r):
            ours = scans.ours("statistical_outlier")["points_out"]
            return {"kept": len(r[1]), "kept_ours": ours}
        bench("StatisticalOutlierK50", impl, lambda: scan.remove_statistical_outlier(SOR_K, SOR_STD), sor_check)

        def ror_check(r):
            ours = scans.ours("radius_outlier")["points_out"]
            return {"kept": len(r[1]), "kept_ours": ours}
        bench("RadiusOutlier", impl, lambda: scan.remove_radius_outlier(ROR_MIN, ROR_RADIUS_MM), ror_check)

        def normals():
            c = o3d.geometry.PointCloud(scan)  # a copy, so every run estimates afresh
            c.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(NORMALS_K))
            return c

        def normals_check(c):
            scans.ours("normals")
            ours = np.asarray(o3d.io.read_point_cloud(scans.path("normals.pcd")).normals)[::97]
            mine = np.asarray(c.normals)[::97]
            deg = np.degrees(np.arccos(np.minimum(1, np.abs(np.einsum("ij,ij->i", ours, mine)))))
            return {"max_angle_to_ours_deg": float(deg.max()), "median_angle_to_ours_deg": float(np.median(deg))}
        bench("NormalsK30", impl, normals, normals_check)

        # Our row's threshold: three times the simulated range noise.
        distance = 3 * truth["options"]["noise_mm"]
        planes = [np.asarray(truth[k], dtype=float) for k in ("base_plane", "rib_plane", "table_plane") if k in truth]

        def plane_check(r):
            angle, offset = plane_error(r[0], planes)
            return {"angle_err_deg": angle, "offset_err_mm": offset, "inliers": len(r[1]),
                    "distance_mm": distance}
        for it in (1000, 10000):
            bench("RansacPlane", impl + str(it),
                  lambda it=it: scan.segment_plane(distance_threshold=distance, ransac_n=3, num_iterations=it),
                  plane_check)
        del scan

    if wanted("EuclideanClusters", "Fpfh", "FpfhPaperRadius"):
        vox = o3d.io.read_point_cloud(scans.voxelised())
        d1 = scans.spacing_mm(scans.voxelised())  # our d1, so that r is our row's to the last digit
        log("open3d_peers: voxelised scan with our normals %s, %d points, d1 %.3f mm" %
            (scans.voxelised(), len(vox.points), d1))

        # DBSCAN with min_points = 1 makes every point a core point, so its clusters are the connected
        # components of the eps-neighbour graph: Euclidean clustering with tolerance eps. Our minimum
        # cluster size is applied afterwards (in the timing).
        def clusters():
            labels = np.asarray(vox.cluster_dbscan(eps=CLUSTER_TOLERANCE_MM, min_points=1))
            sizes = np.bincount(labels[labels >= 0])
            return labels, np.sort(sizes[sizes >= CLUSTER_MIN])[::-1]

        def cluster_check(r):
            labels, kept = r
            ours = scans.ours("euclidean_clusters")
            return {"clusters": len(kept), "largest": int(kept[0]) if len(kept) else 0,
                    "unassigned": int(len(labels) - kept.sum()),
                    "clusters_ours": ours["stages"][0]["diagnostics"]["count"],
                    "unassigned_ours": ours["stages"][0]["diagnostics"]["unassigned"]}
        bench("EuclideanClusters", impl, clusters, cluster_check)

        def fpfh_check(radius):
            def check(f):
                h = np.asarray(f.data).T
                pcl_style = h - own_spfh(vox, radius)
                thirds = pcl_style.reshape(-1, 3, 11).sum(axis=2)
                has = thirds[:, 0] > 0  # PCL's and ours are all 0 without a neighbour within r
                # Each third of PCL's histogram sums to 100; far from that means the definitions differ.
                # Seed 002's weld-line test (bin 16 < 50) counted over all points, as our counter does.
                return {"radius_mm": radius, "third_sum_err": float(np.abs(thirds[has] - 100).max()),
                        "no_neighbour": int((~has).sum()), "weld_test_points": int((pcl_style[:, 16] < 50).sum())}
            return check

        kdt = o3d.geometry.KDTreeSearchParamRadius
        for op, radius in (("Fpfh", FPFH_RADIUS_FACTOR * d1), ("FpfhPaperRadius", FPFH_PAPER_RADIUS_MM)):
            # Pure radius, as pcl::FPFHEstimation::setRadiusSearch and ours; the docs' hybrid search
            # (at most 100 neighbours) is a different, truncated feature when more lie within r.
            bench(op, impl, lambda r=radius: o3d.pipelines.registration.compute_fpfh_feature(vox, kdt(r)),
                  fpfh_check(radius))
            bench(op, impl + "-maxnn100", lambda r=radius: o3d.pipelines.registration.compute_fpfh_feature(
                vox, o3d.geometry.KDTreeSearchParamHybrid(r, FPFH_DOCS_MAX_NN)))

    if a.json:
        write_json_atomically(a.json, {"context": {"library": "Open3D " + o3d.__version__, "threads": threads},
                                       "benchmarks": rows})


if __name__ == "__main__":
    main()
