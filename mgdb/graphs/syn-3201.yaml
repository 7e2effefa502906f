id: syn-3201
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_r+squat+rest
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_r
  left_arm_pose: squat
  right_arm_pose: rest
nodes:
- {id: 0, label: UNLABELED, length: 0.028548886992424444, volume: 0.0026123703419131767,
  height: 0.5909090909090909}
- {id: 1, label: UNLABELED, length: 0.02456694147299512, volume: 0.0011525163273146367,
  height: 0.6136363636363635}
- {id: 2, label: ARM_B, length: 0.13592945776426454, volume: 0.09865539761813291,
  height: 0.7758537758537758}
- {id: 3, label: BODY, length: 0.059355737174159526, volume: 0.16396465616596234,
  height: 0.6818181818181819}
- {id: 4, label: LEG_B, length: 0.21443093776487013, volume: 0.23519016519400687,
  height: 0.2812987012987012}
- {id: 5, label: HEAD, length: 0.07412921021341734, volume: 0.11893968497887052, height: 0.8961038961038961}
- {id: 6, label: UNLABELED, length: 0.012062490224981945, volume: 0.009988474836726852,
  height: 0.7792207792207791}
- {id: 7, label: LEG_A, length: 0.22070965101807374, volume: 0.2640799077986938, height: 0.2987012987012987}
- {id: 8, label: ARM_A, length: 0.1651716507575952, volume: 0.10257395313100268, height: 0.8610038610038608}
- {id: 9, label: UNLABELED, length: 0.014437877114822162, volume: 0.0006146753745678063,
  height: 0.8636363636363635}
- {id: 10, label: UNLABELED, length: 0.014181109566552967, volume: 0.00030733768728390316,
  height: 0.8652597402597401}
- {id: 11, label: UNLABELED, length: 0.0106989685773077, volume: 0.0005378409527468305,
  height: 0.8679653679653678}
- {id: 12, label: UNLABELED, length: 0.025777081358535067, volume: 0.0013830195927775643,
  height: 0.8545454545454544}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [3, 7]
- [3, 8]
- [4, 7]
- [5, 6]
- [6, 8]
- [8, 9]
- [8, 11]
- [9, 11]
- [10, 11]
- [10, 12]
- [11, 12]
