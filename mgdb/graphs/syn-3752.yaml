id: syn-3752
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 90
nodes:
- {id: 0, label: ARM_B, length: 0.11114689345469496, volume: 0.09475858507616834,
  height: 0.7100521574205783}
- {id: 1, label: LEG_B, length: 0.27200255542290247, volume: 0.23108701265169118,
  height: 0.2603028560475367}
- {id: 2, label: HEAD, length: 0.07600261753007506, volume: 0.12148205525432479, height: 0.9115186615186613}
- {id: 3, label: BODY, length: 0.02660503925719105, volume: 0.030983733539891554,
  height: 0.7894144144144145}
- {id: 4, label: LOWBODY, length: 0.08839369401486621, volume: 0.1735089078233927,
  height: 0.6685971685971686}
- {id: 5, label: LEG_A, length: 0.28131379450291855, volume: 0.24490059385489282,
  height: 0.26043390329104615}
- {id: 6, label: ARM_A, length: 0.14453540581735186, volume: 0.10327911179963851,
  height: 0.7440266353309833}
edges:
- [0, 3]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
