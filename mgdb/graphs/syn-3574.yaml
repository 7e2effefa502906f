id: syn-3574
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat+walk_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
  left_arm_pose: walk_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.01658274143912459, volume: 0.00040448399399052354,
  height: 0.9794520547945206}
- {id: 1, label: UNLABELED, length: 0.020781707198576607, volume: 0.0008089679879810471,
  height: 0.9794520547945206}
- {id: 2, label: ARM_B, length: 0.20142983667927106, volume: 0.1060325898532301, height: 0.7645316549426138}
- {id: 3, label: LEG_B, length: 0.21313451570951966, volume: 0.26719056974459726,
  height: 0.21819960861056747}
- {id: 4, label: BODY, length: 0.059345320488535074, volume: 0.13977811163758236,
  height: 0.5146771037181997}
- {id: 5, label: HEAD, length: 0.087816473217554, volume: 0.12117184791401826, height: 0.7527036770007208}
- {id: 6, label: LEG_A, length: 0.21899010434502533, volume: 0.2547671327863169, height: 0.21819960861056747}
- {id: 7, label: ARM_A, length: 0.18191930092239383, volume: 0.1098462960822836, height: 0.5145044319097503}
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
