id: syn-3817
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2010
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2010
nodes:
- {id: 0, label: ARM_A, length: 0.12525667077146413, volume: 0.08601596703579706,
  height: 0.7321187584345478}
- {id: 1, label: LEG_A, length: 0.2059208008028728, volume: 0.11601854236415142, height: 0.18065268065268064}
- {id: 2, label: BODY, length: 0.027957491150656565, volume: 0.03721349472057687,
  height: 0.7991452991452992}
- {id: 3, label: HEAD_UPARM, length: 0.09749824689204867, volume: 0.15645119752768477,
  height: 0.9102564102564101}
- {id: 4, label: LEG_B, length: 0.2113619796863315, volume: 0.10442956476950811, height: 0.18790064102564102}
- {id: 5, label: BODY_LEGS, length: 0.1975198675600886, volume: 0.4142415657996395,
  height: 0.5770609318996415}
- {id: 6, label: ARM_B, length: 0.13448494313653772, volume: 0.08562966778264229,
  height: 0.6476495726495725}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [5, 6]
