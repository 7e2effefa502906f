id: syn-4635
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4425
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4425
nodes:
- {id: 0, label: BODY_LEGS, length: 0.12361571400478599, volume: 0.2896490448689471,
  height: 0.5609756097560975}
- {id: 1, label: BODY, length: 0.041515807405085974, volume: 0.056419369169258105,
  height: 0.7439024390243902}
- {id: 2, label: LOWARM_A, length: 0.14176860981580344, volume: 0.08847919443210424,
  height: 0.6444937176644495}
- {id: 3, label: HEAD_UPARM, length: 0.108735878763708, volume: 0.1957648452539612,
  height: 0.8958897922312558}
- {id: 4, label: ARM_A, length: 0.15337020977382462, volume: 0.10943284466163186,
  height: 0.7334747260516084}
- {id: 5, label: LEG_B, length: 0.2171896104105649, volume: 0.12535169554272174, height: 0.19137783483097992}
- {id: 6, label: LEG_A, length: 0.21380416982622708, volume: 0.13490300607137568,
  height: 0.1877214925995414}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [5, 6]
