id: syn-4232
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 720
nodes:
- {id: 0, label: ARM_B, length: 0.18463764822160297, volume: 0.09173212621488484,
  height: 0.8381344307270232}
- {id: 1, label: BODY, length: 0.013541621552406277, volume: 0.01571029157236054,
  height: 0.7901234567901235}
- {id: 2, label: HEAD, length: 0.0782078880490713, volume: 0.11103714551990414, height: 0.888888888888889}
- {id: 3, label: LEG_B, length: 0.2042200250283037, volume: 0.16921847956330716, height: 0.23467341985860501}
- {id: 4, label: LOWBODY, length: 0.12467442717061328, volume: 0.3568100119824258,
  height: 0.6293004115226338}
- {id: 5, label: ARM_A, length: 0.17602644738447606, volume: 0.09972041006523764,
  height: 0.8846317581949765}
- {id: 6, label: LEG_A, length: 0.2186919425935263, volume: 0.1557715350818799, height: 0.2531947151830193}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
