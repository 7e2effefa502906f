id: syn-0972
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.26677124670491126, volume: 0.10814395614112651,
  height: 0.8253968253968254}
- {id: 1, label: BODY_LEGS, length: 0.37418901119722126, volume: 0.666018215580511,
  height: 0.3399318859088974}
- {id: 2, label: HEAD, length: 0.11376973456009604, volume: 0.12184985409850561, height: 0.8078703703703703}
- {id: 3, label: ARM_A, length: 0.24527000753777145, volume: 0.10398797417985674,
  height: 0.6502057613168726}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
