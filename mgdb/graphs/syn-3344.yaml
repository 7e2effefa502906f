id: syn-3344
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.014949862425251367, volume: 0.00059580552907531,
  height: 0.7467105263157895}
- {id: 1, label: UNLABELED, length: 0.014949862425251379, volume: 0.002144899904671116,
  height: 0.7664473684210525}
- {id: 2, label: ARM_B, length: 0.09870854340200025, volume: 0.07429694947569115,
  height: 0.8333333333333331}
- {id: 3, label: UNLABELED, length: 0.014949862425251367, volume: 0.00017874165872259297,
  height: 0.7598684210526314}
- {id: 4, label: UNLABELED, length: 0.01855548452055945, volume: 0.0008341277407054338,
  height: 0.7736842105263158}
- {id: 5, label: LEG_B, length: 0.19082158398691, volume: 0.22402287893231654, height: 0.4577723378212974}
- {id: 6, label: LOWBODY, length: 0.015108350963015311, volume: 0.024487607244995237,
  height: 0.8403508771929824}
- {id: 7, label: LOWBODY, length: 0.07586017665345214, volume: 0.13852478551000955,
  height: 0.7052631578947369}
- {id: 8, label: LEG_A, length: 0.23135829765799673, volume: 0.27287893231649196,
  height: 0.29121151936444883}
- {id: 9, label: BODY, length: 0.06152548777498113, volume: 0.02329599618684462, height: 0.8890977443609024}
- {id: 10, label: LOWBODY, length: 0.05776860659171137, volume: 0.030386081982840804,
  height: 0.7824561403508772}
- {id: 11, label: HEAD_UPARM, length: 0.057971936231892104, volume: 0.12905147759771213,
  height: 0.9196356275303641}
- {id: 12, label: ARM_A, length: 0.1474719449417274, volume: 0.07930171591992374,
  height: 0.8101018675721561}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 6]
- [2, 9]
- [5, 7]
- [5, 8]
- [6, 7]
- [6, 9]
- [6, 10]
- [6, 11]
- [6, 12]
- [7, 8]
- [7, 10]
- [7, 11]
- [7, 12]
- [10, 11]
- [10, 12]
- [11, 12]
