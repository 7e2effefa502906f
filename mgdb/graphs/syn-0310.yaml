id: syn-0310
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l+squat+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
  left_arm_pose: squat
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.14208438236055126, volume: 0.0842122083732822, height: 0.7052785923753667}
- {id: 1, label: HEAD, length: 0.08252906980757128, volume: 0.1142537551933525, height: 0.8870967741935483}
- {id: 2, label: BODY, length: 0.0812970721606261, volume: 0.20262064557366571, height: 0.6370967741935484}
- {id: 3, label: UNLABELED, length: 0.013004762323137508, volume: 0.004953659316075424,
  height: 0.7580645161290323}
- {id: 4, label: LEG_B, length: 0.24500684871376474, volume: 0.2577500798977309, height: 0.2671629445822993}
- {id: 5, label: ARM_A, length: 0.20676580104939613, volume: 0.10051134547778842,
  height: 0.8216845878136201}
- {id: 6, label: LEG_A, length: 0.22931206358495287, volume: 0.2356983061681048, height: 0.2639653815892997}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [4, 6]
