id: syn-0524
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2470396732438444, volume: 0.10396641255109934, height: 0.8301960784313726}
- {id: 1, label: BODY_LEGS, length: 0.3968709720667875, volume: 0.6728538283062646,
  height: 0.31844466600199395}
- {id: 2, label: HEAD, length: 0.10904968144552372, volume: 0.11976577173792952, height: 0.7698529411764705}
- {id: 3, label: ARM_A, length: 0.2470396732438444, volume: 0.10341398740470668, height: 0.8301960784313726}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
