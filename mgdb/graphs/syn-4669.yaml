id: syn-4669
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 465
nodes:
- {id: 0, label: ARM_A, length: 0.16528085022938363, volume: 0.06544369221809711,
  height: 0.7710170487948267}
- {id: 1, label: UNLABELED, length: 0.023402722315067157, volume: 0.0005823687850331222,
  height: 0.7088477366255145}
- {id: 2, label: HEAD, length: 0.07328935631527113, volume: 0.1147994467496542, height: 0.9191651969429747}
- {id: 3, label: BODY, length: 0.03134759019989595, volume: 0.042003348620513935,
  height: 0.8032921810699588}
- {id: 4, label: LEG_A, length: 0.1449615559366391, volume: 0.08094926111960397, height: 0.1262002743484225}
- {id: 5, label: BODY_LEGS, length: 0.21409852269034635, volume: 0.5093542986095945,
  height: 0.5308641975308641}
- {id: 6, label: LEG_B, length: 0.13027075682473818, volume: 0.07861978597947149,
  height: 0.1397530864197531}
- {id: 7, label: ARM_B, length: 0.19043985602176963, volume: 0.10635509936667394,
  height: 0.8016975308641975}
- {id: 8, label: UNLABELED, length: 0.026908789466889026, volume: 0.001892698551357647,
  height: 0.7358024691358025}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [2, 3]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [7, 8]
