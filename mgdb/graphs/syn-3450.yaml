id: syn-3450
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19814536157829662, volume: 0.11339210240309143,
  height: 0.7713821138211383}
- {id: 1, label: LEG_B, length: 0.2285193137296086, volume: 0.2473131264340056, height: 0.2565925925925926}
- {id: 2, label: BODY, length: 0.07154071648407546, volume: 0.16821639898562976, height: 0.6274509803921569}
- {id: 3, label: HEAD, length: 0.08438599546327188, volume: 0.12130177514792902, height: 0.8792982456140349}
- {id: 4, label: LEG_A, length: 0.2192632511664506, volume: 0.23819587006400197, height: 0.2763888888888889}
- {id: 5, label: ARM_A, length: 0.19814536157829662, volume: 0.11158072696534237,
  height: 0.7713821138211383}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
