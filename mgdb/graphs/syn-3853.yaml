id: syn-3853
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 450
nodes:
- {id: 0, label: LEG_B, length: 0.24743726112175823, volume: 0.23576583801122694,
  height: 0.2946236559139784}
- {id: 1, label: LEG_A, length: 0.2425814395933795, volume: 0.2586206896551724, height: 0.36247877758913394}
- {id: 2, label: BODY, length: 0.0765375612939971, volume: 0.1686714782143812, height: 0.7115102639296187}
- {id: 3, label: ARM_A, length: 0.17644450714843696, volume: 0.10812616947340283,
  height: 0.7294066820276496}
- {id: 4, label: ARM_B, length: 0.15947233583778225, volume: 0.10251269713980218,
  height: 0.6769354838709677}
- {id: 5, label: HEAD, length: 0.0975268950046459, volume: 0.12630312750601444, height: 0.8913810483870969}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
