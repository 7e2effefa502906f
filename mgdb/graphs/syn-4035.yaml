id: syn-4035
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1500
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1500
nodes:
- {id: 0, label: ARM_B, length: 0.15629546191329657, volume: 0.09869862131168664,
  height: 0.8221127531472359}
- {id: 1, label: LEG_B, length: 0.2295827906933626, volume: 0.24558690890349186, height: 0.2720561092654116}
- {id: 2, label: BODY, length: 0.06771992792464968, volume: 0.1819353176137096, height: 0.6122448979591837}
- {id: 3, label: HEAD, length: 0.08868217843664883, volume: 0.11480479319675302, height: 0.8720821661998135}
- {id: 4, label: LOWBODY, length: 0.013257662705340307, volume: 0.012369540007730963,
  height: 0.49206349206349204}
- {id: 5, label: ARM_A, length: 0.15980059668469018, volume: 0.08942146630588842,
  height: 0.6796002351557907}
- {id: 6, label: LOWBODY, length: 0.059502587169340794, volume: 0.06829016879268136,
  height: 0.38888888888888895}
- {id: 7, label: LEG_A, length: 0.22515879447267095, volume: 0.18889318386805826,
  height: 0.25692137320044295}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 6]
- [4, 7]
- [6, 7]
