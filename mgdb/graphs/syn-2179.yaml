id: syn-2179
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 1
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1879890771533407, volume: 0.12335777574091047, height: 0.8361244019138756}
- {id: 1, label: LEG_B, length: 0.14014523508227303, volume: 0.07516040329972501,
  height: 0.1514985380116959}
- {id: 2, label: BODY_LEGS, length: 0.18950486624612348, volume: 0.48838985640085547,
  height: 0.5326367389060888}
- {id: 3, label: BODY, length: 0.038421765232148075, volume: 0.03376107546593339,
  height: 0.7894736842105263}
- {id: 4, label: HEAD, length: 0.07450499351000277, volume: 0.11365719523373051, height: 0.9078947368421052}
- {id: 5, label: LEG_A, length: 0.13798616978066253, volume: 0.07806293919951114,
  height: 0.15423976608187134}
- {id: 6, label: ARM_A, length: 0.1730216438818808, volume: 0.08279865566758325, height: 0.9233212341197822}
- {id: 7, label: UNLABELED, length: 0.02044589407826258, volume: 0.0008402077604644057,
  height: 0.9703947368421053}
- {id: 8, label: UNLABELED, length: 0.037980355035306154, volume: 0.003971891231286282,
  height: 0.9943609022556392}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
