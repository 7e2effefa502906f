id: syn-4025
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1020
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1020
nodes:
- {id: 0, label: LEG_B, length: 0.08212320680828619, volume: 0.048605681522022416,
  height: 0.27777777777777785}
- {id: 1, label: LEG_A, length: 0.08645291432013437, volume: 0.03831118060985145,
  height: 0.07021604938271604}
- {id: 2, label: LEG_B, length: 0.045509848141166126, volume: 0.06997654417513682,
  height: 0.43106995884773663}
- {id: 3, label: BODY_LEGS, length: 0.12455936065098656, volume: 0.3364607766484233,
  height: 0.6454124579124579}
- {id: 4, label: LEG_A, length: 0.05473624983494219, volume: 0.01707062809486578,
  height: 0.3677983539094651}
- {id: 5, label: LEG_B, length: 0.12614226584839966, volume: 0.08978368517070628,
  height: 0.2687389770723104}
- {id: 6, label: LEG_A, length: 0.049848839501298536, volume: 0.07036747458952307,
  height: 0.45949074074074076}
- {id: 7, label: ARM_B, length: 0.18320396203766118, volume: 0.11845191555903051,
  height: 0.882183908045977}
- {id: 8, label: BODY, length: 0.01483297508397675, volume: 0.01811310919989575, height: 0.8070987654320987}
- {id: 9, label: HEAD, length: 0.07889362286338979, volume: 0.10959082616627575, height: 0.915954415954416}
- {id: 10, label: ARM_A, length: 0.1536967549097585, volume: 0.08326817826426897,
  height: 0.7391975308641976}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 6]
- [5, 6]
- [7, 8]
- [8, 9]
- [8, 10]
- [9, 10]
