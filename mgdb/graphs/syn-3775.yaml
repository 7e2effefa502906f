id: syn-3775
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:750
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 750
nodes:
- {id: 0, label: ARM_B, length: 0.17789061871046716, volume: 0.10385564065948333,
  height: 0.7742504409171076}
- {id: 1, label: LEG_B, length: 0.20647450353165503, volume: 0.17356873945216153,
  height: 0.2395382395382395}
- {id: 2, label: HEAD, length: 0.09711413724691036, volume: 0.11969362586005454, height: 0.8956916099773241}
- {id: 3, label: BODY_LEGS, length: 0.1290736009744709, volume: 0.3350642606776581,
  height: 0.6332497911445281}
- {id: 4, label: LEG_A, length: 0.2228804263340771, volume: 0.16772685966506556, height: 0.2263038548752834}
- {id: 5, label: ARM_A, length: 0.16656671320241948, volume: 0.10009087368557705,
  height: 0.7758730158730159}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
