id: syn-4641
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1005
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1005
nodes:
- {id: 0, label: LEG_B, length: 0.06001606946189766, volume: 0.03876478318002628,
  height: 0.2304404996712689}
- {id: 1, label: LEG_A, length: 0.03006618118472082, volume: 0.02124397722295225,
  height: 0.34615384615384615}
- {id: 2, label: LEG_B, length: 0.065124570338892, volume: 0.016133742152138995, height: 0.32248520710059164}
- {id: 3, label: LEG_A, length: 0.040415688200257, volume: 0.049277266754270695, height: 0.43589743589743585}
- {id: 4, label: LEG_B, length: 0.06435433832339939, volume: 0.03255949773689589,
  height: 0.05698005698005699}
- {id: 5, label: BODY_LEGS, length: 0.11783687592811605, volume: 0.3253759672944955,
  height: 0.6285767372723894}
- {id: 6, label: LEG_A, length: 0.1590856086956967, volume: 0.16250547525186157, height: 0.3344729344729344}
- {id: 7, label: ARM_B, length: 0.18848338060702186, volume: 0.1287049204263396, height: 0.8280830280830281}
- {id: 8, label: BODY, length: 0.019589033850751024, volume: 0.022266024237114903,
  height: 0.8002136752136751}
- {id: 9, label: HEAD, length: 0.07785745243891884, volume: 0.11417725215359906, height: 0.9102564102564101}
- {id: 10, label: ARM_A, length: 0.17717080097032878, volume: 0.08899109359030515,
  height: 0.712121212121212}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [5, 8]
- [7, 8]
- [8, 9]
- [8, 10]
- [9, 10]
