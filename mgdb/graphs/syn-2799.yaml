id: syn-2799
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l+walk_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
  left_arm_pose: walk_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1690179430912497, volume: 0.10754414125200641, height: 0.7478978978978977}
- {id: 1, label: LEG_B, length: 0.25512342010047234, volume: 0.24333868378812196,
  height: 0.2652761457109283}
- {id: 2, label: BODY, length: 0.07901576604821715, volume: 0.19828785446762973, height: 0.6489136195018547}
- {id: 3, label: LEG_A, length: 0.23454211891436852, volume: 0.25115034777956124,
  height: 0.28349626221966656}
- {id: 4, label: UNLABELED, length: 0.015460154965353082, volume: 0.008025682182985553,
  height: 0.7807807807807807}
- {id: 5, label: HEAD, length: 0.07337884802663998, volume: 0.10679507758159443, height: 0.8986486486486486}
- {id: 6, label: ARM_A, length: 0.17346174885369917, volume: 0.08485821294810057,
  height: 0.654054054054054}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
