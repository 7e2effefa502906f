id: syn-2719
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.11967119288111401, volume: 0.08395669291338582,
  height: 0.646875}
- {id: 1, label: LEG_B, length: 0.26574651350140444, volume: 0.25984251968503935,
  height: 0.24558423913043476}
- {id: 2, label: BODY, length: 0.049972839146720426, volume: 0.019783464566929133,
  height: 0.7453124999999999}
- {id: 3, label: LOWBODY, length: 0.07269676820956428, volume: 0.12273622047244094,
  height: 0.5947916666666667}
- {id: 4, label: HEAD_UPARM, length: 0.09597248980693264, volume: 0.17696850393700786,
  height: 0.8663194444444445}
- {id: 5, label: LEG_A, length: 0.2758266453932912, volume: 0.2487204724409449, height: 0.24524456521739127}
- {id: 6, label: ARM_A, length: 0.1201135510609731, volume: 0.08799212598425196, height: 0.646875}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
