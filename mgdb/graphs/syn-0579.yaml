id: syn-0579
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.22038408226656184, volume: 0.10494984014992835,
  height: 0.5978084415584415}
- {id: 1, label: BODY_LEGS, length: 0.39548792238797154, volume: 0.683827582405468,
  height: 0.30739599383667177}
- {id: 2, label: BODY, length: 0.024388889028047554, volume: 0.01863080145518686,
  height: 0.6534090909090908}
- {id: 3, label: HEAD, length: 0.09981491732592233, volume: 0.11233601587476574, height: 0.7443181818181819}
- {id: 4, label: ARM_A, length: 0.22375148513543844, volume: 0.07937382868481976,
  height: 0.8295454545454545}
- {id: 5, label: UNLABELED, length: 0.036172703856058294, volume: 0.0008819314298313307,
  height: 0.993181818181818}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
