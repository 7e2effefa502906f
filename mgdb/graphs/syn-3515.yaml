id: syn-3515
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+t_pose+t_pose+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: t_pose
  left_arm_pose: t_pose
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18635216413685157, volume: 0.10865130789536838,
  height: 0.9067850348763473}
- {id: 1, label: LEG_B, length: 0.23624074390801497, volume: 0.24682025437964963,
  height: 0.26756080927483517}
- {id: 2, label: BODY, length: 0.07161411454676071, volume: 0.1711063114950804, height: 0.6693440428380188}
- {id: 3, label: HEAD, length: 0.08429886596325313, volume: 0.12119030477561797, height: 0.8969210174029452}
- {id: 4, label: LEG_A, length: 0.235874478374766, volume: 0.23812095032397407, height: 0.26756080927483517}
- {id: 5, label: ARM_A, length: 0.18561963307035348, volume: 0.11411087113030957,
  height: 0.8484464172479391}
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
