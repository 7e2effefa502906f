id: syn-4321
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 390
nodes:
- {id: 0, label: UNLABELED, length: 0.039622422176739946, volume: 0.008577646908206376,
  height: 0.7828947368421052}
- {id: 1, label: ARM_B, length: 0.040153075629130626, volume: 0.03264626808347202,
  height: 0.8311403508771931}
- {id: 2, label: ARM_A, length: 0.16810563649714497, volume: 0.033926513890667004,
  height: 0.6578947368421054}
- {id: 3, label: ARM_A, length: 0.16181295948272886, volume: 0.11150940980668288,
  height: 0.7139588100686499}
- {id: 4, label: BODY, length: 0.02511024938712033, volume: 0.02394059659454615, height: 0.8092105263157895}
- {id: 5, label: HEAD, length: 0.09332426121509647, volume: 0.11803866342337728, height: 0.9144736842105262}
- {id: 6, label: BODY_LEGS, length: 0.47187139561203884, volume: 0.6713609012930483,
  height: 0.36543062200956944}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
