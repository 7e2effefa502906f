id: syn-3649
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat+lunge_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
  left_arm_pose: lunge_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.016174533259349335, volume: 0.00041074991198216174,
  height: 0.9794520547945206}
- {id: 1, label: UNLABELED, length: 0.020270135399709958, volume: 0.0008214998239643235,
  height: 0.9794520547945206}
- {id: 2, label: ARM_B, length: 0.19684731272100953, volume: 0.1083792982044361, height: 0.7645316549426138}
- {id: 3, label: LEG_B, length: 0.20788790114796152, volume: 0.2678089426123694, height: 0.21819960861056747}
- {id: 4, label: BODY, length: 0.05788444953762895, volume: 0.14434925478230257, height: 0.5146771037181997}
- {id: 5, label: HEAD, length: 0.09211811446325234, volume: 0.12169933106442907, height: 0.7527036770007208}
- {id: 6, label: LEG_A, length: 0.2135993459947464, volume: 0.25425419551695816, height: 0.21819960861056747}
- {id: 7, label: ARM_A, length: 0.1952182074763419, volume: 0.10227672808355827, height: 0.735159817351598}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
