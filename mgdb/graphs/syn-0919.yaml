id: syn-0919
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 1
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWBODY, length: 0.056547578816800996, volume: 0.10959715639810427,
  height: 0.6527777777777778}
- {id: 1, label: LEG_B, length: 0.2278181382720978, volume: 0.23451252538930267, height: 0.2850378787878787}
- {id: 2, label: ARM_B, length: 0.11663755862755643, volume: 0.10257278266756942,
  height: 0.7949735449735449}
- {id: 3, label: LOWBODY, length: 0.08549240439402772, volume: 0.050778605280974956,
  height: 0.6787037037037038}
- {id: 4, label: BODY, length: 0.020237352484373625, volume: 0.01497968855788761,
  height: 0.7465277777777778}
- {id: 5, label: LEG_A, length: 0.2127458167026328, volume: 0.2409444820582262, height: 0.3402777777777777}
- {id: 6, label: UNLABELED, length: 0.024961219733822922, volume: 0.0063473256601218695,
  height: 0.6805555555555556}
- {id: 7, label: UNLABELED, length: 0.023230707663648802, volume: 0.0018618821936357483,
  height: 0.7277777777777776}
- {id: 8, label: HEAD, length: 0.0900299947225824, volume: 0.14006431956668924, height: 0.8949652777777777}
- {id: 9, label: UNLABELED, length: 0.019052881953984163, volume: 0.0032159783344617473,
  height: 0.6979166666666666}
- {id: 10, label: ARM_A, length: 0.12324634662847228, volume: 0.09512525389302642,
  height: 0.7645202020202019}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 5]
- [2, 4]
- [2, 8]
- [2, 10]
- [3, 4]
- [3, 9]
- [3, 10]
- [4, 8]
- [4, 10]
- [6, 7]
- [6, 9]
- [7, 9]
- [8, 10]
- [9, 10]
