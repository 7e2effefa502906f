id: syn-2009
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_l+lunge_l+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_l
  left_arm_pose: lunge_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: UNLABELED, length: 0.037435145539922686, volume: 0.007028504490433425,
  height: 0.6864564007421151}
- {id: 1, label: LOWBODY, length: 0.024143758717932697, volume: 0.029871144084342056,
  height: 0.6857142857142857}
- {id: 2, label: ARM_B, length: 0.16724079511437945, volume: 0.10181569699336196,
  height: 0.7808441558441558}
- {id: 3, label: LOWBODY, length: 0.04369800872203913, volume: 0.08278016399843811,
  height: 0.6428571428571427}
- {id: 4, label: LEG_B, length: 0.23693493679882802, volume: 0.25956657555642326,
  height: 0.2643239113827349}
- {id: 5, label: BODY, length: 0.034221144824931625, volume: 0.06325654041390083,
  height: 0.7421150278293135}
- {id: 6, label: HEAD, length: 0.06990278569814869, volume: 0.1181179226864506, height: 0.9017857142857142}
- {id: 7, label: ARM_A, length: 0.1823471692348067, volume: 0.10093713393205779, height: 0.8767988767988766}
- {id: 8, label: LEG_A, length: 0.204076255349011, volume: 0.23662631784459195, height: 0.45708639186900063}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [2, 5]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 5]
- [3, 8]
- [4, 8]
- [5, 6]
- [5, 7]
- [6, 7]
