id: syn-3802
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1560
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1560
nodes:
- {id: 0, label: ARM_A, length: 0.17509243318162512, volume: 0.09939378630967416,
  height: 0.6925925925925926}
- {id: 1, label: LEG_A, length: 0.25051376465215075, volume: 0.1338721899469563, height: 0.20637254901960786}
- {id: 2, label: BODY_LEGS, length: 0.2105891078095228, volume: 0.4771406920939631,
  height: 0.6122311827956991}
- {id: 3, label: HEAD_UPARM, length: 0.11313613124201641, volume: 0.16822429906542058,
  height: 0.9}
- {id: 4, label: LEG_B, length: 0.25066856311468483, volume: 0.12136903258398585,
  height: 0.21335784313725492}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
