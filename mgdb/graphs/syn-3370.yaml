id: syn-3370
topology: ARM_C+BODY+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 1
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_C, length: 0.17316018464932853, volume: 0.12914755465538807,
  height: 0.7396738302088098}
- {id: 1, label: LEG_B, length: 0.3048312278671817, volume: 0.24453446119020672, height: 0.2799145299145299}
- {id: 2, label: BODY, length: 0.03334835338004532, volume: 0.03550366354917495, height: 0.6248285322359396}
- {id: 3, label: LOWARM_A, length: 0.04125681988713378, volume: 0.05659141001965806,
  height: 0.7031158142269253}
- {id: 4, label: HEAD_UPARM, length: 0.14137718041820774, volume: 0.28956930958479776,
  height: 0.8703703703703703}
- {id: 5, label: LEG_A, length: 0.306026233798103, volume: 0.24465360100077438, height: 0.28564512224642946}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
