id: syn-4538
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 555
nodes:
- {id: 0, label: LEG_B, length: 0.17557688772484098, volume: 0.16675257731958762,
  height: 0.2869532428355958}
- {id: 1, label: BODY_LEGS, length: 0.05885155441029485, volume: 0.16666666666666666,
  height: 0.5435729847494554}
- {id: 2, label: LEG_A, length: 0.2142979482847026, volume: 0.16391752577319588, height: 0.23544266191325017}
- {id: 3, label: LOWBODY, length: 0.06540352930803577, volume: 0.10618556701030926,
  height: 0.6833333333333333}
- {id: 4, label: LOWBODY, length: 0.05736702577111221, volume: 0.054553264604811,
  height: 0.5822440087145969}
- {id: 5, label: BODY, length: 0.025959014159401047, volume: 0.028522336769759446,
  height: 0.786764705882353}
- {id: 6, label: ARM_A, length: 0.14207263928132804, volume: 0.11529209621993126,
  height: 0.680905695611578}
- {id: 7, label: ARM_B, length: 0.1520890883121312, volume: 0.07268041237113401, height: 0.7651727357609712}
- {id: 8, label: HEAD, length: 0.07725813128371686, volume: 0.12491408934707902, height: 0.9113876319758673}
- {id: 9, label: UNLABELED, length: 0.031124181464436393, volume: 0.0005154639175257732,
  height: 0.5176470588235295}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 9]
- [5, 6]
- [5, 7]
- [5, 8]
- [7, 8]
