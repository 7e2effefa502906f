id: syn-4648
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 285
nodes:
- {id: 0, label: UNLABELED, length: 0.030483451986837336, volume: 0.002733734281027884,
  height: 0.6869918699186992}
- {id: 1, label: ARM_B, length: 0.17574171369995611, volume: 0.10442864953526518,
  height: 0.7361111111111112}
- {id: 2, label: LEG_B, length: 0.22631317976785878, volume: 0.24962899320471765,
  height: 0.23414634146341473}
- {id: 3, label: BODY, length: 0.08344228056265725, volume: 0.19253300007810673, height: 0.5975609756097562}
- {id: 4, label: UNLABELED, length: 0.01305224121765702, volume: 0.005076935093337499,
  height: 0.7086720867208671}
- {id: 5, label: HEAD, length: 0.06923100478253733, volume: 0.12067484183394517, height: 0.816531165311653}
- {id: 6, label: LEG_A, length: 0.21684771067807673, volume: 0.22580645161290322,
  height: 0.26422764227642287}
- {id: 7, label: ARM_A, length: 0.18488841730441938, volume: 0.0991173943606967, height: 0.8674550381867457}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
