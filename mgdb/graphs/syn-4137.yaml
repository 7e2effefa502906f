id: syn-4137
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_B, length: 0.21120144844173538, volume: 0.1064935064935065, height: 0.7680497398807258}
- {id: 1, label: HEAD, length: 0.07832244899832763, volume: 0.1267259056732741, height: 0.901095461658842}
- {id: 2, label: LOWBODY, length: 0.07699328823107607, volume: 0.19138755980861244,
  height: 0.6485133020344289}
- {id: 3, label: LEG_B, length: 0.22765982205899402, volume: 0.2380041011619959, height: 0.26568501920614607}
- {id: 4, label: BODY, length: 0.016281199083430863, volume: 0.024470266575529736,
  height: 0.7762128325508606}
- {id: 5, label: LEG_A, length: 0.23341893633383257, volume: 0.22857142857142856,
  height: 0.2729711602951039}
- {id: 6, label: ARM_A, length: 0.1561228568526036, volume: 0.08434723171565277, height: 0.8947015425888666}
edges:
- [0, 2]
- [0, 4]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 6]
