id: syn-0531
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.15626271035104036, volume: 0.10428200203366851,
  height: 0.6465116279069767}
- {id: 1, label: LEG_B, length: 0.2759237342997746, volume: 0.2648288329002373, height: 0.22916666666666674}
- {id: 2, label: BODY, length: 0.07315587985409526, volume: 0.15930403344254887, height: 0.5764119601328903}
- {id: 3, label: HEAD, length: 0.08707971315114948, volume: 0.12382781606598126, height: 0.7609011627906976}
- {id: 4, label: LEG_A, length: 0.22949858913524707, volume: 0.24291040560388658,
  height: 0.3871242200794101}
- {id: 5, label: ARM_A, length: 0.17807937320869321, volume: 0.10484690995367756,
  height: 0.8313953488372091}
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
