id: syn-4604
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1545
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1545
nodes:
- {id: 0, label: ARM_A, length: 0.18550710340570026, volume: 0.10979031305375073,
  height: 0.7306067588325651}
- {id: 1, label: LEG_A, length: 0.20768864166563603, volume: 0.12906083874778498,
  height: 0.2084500466853408}
- {id: 2, label: BODY_LEGS, length: 0.17125843283623463, volume: 0.38858535144713524,
  height: 0.6011284722222223}
- {id: 3, label: HEAD, length: 0.1026542980518944, volume: 0.15253987005316003, height: 0.8984788359788358}
- {id: 4, label: ARM_B, length: 0.12546863099264727, volume: 0.09856763142350855,
  height: 0.7185374149659866}
- {id: 5, label: LEG_B, length: 0.20742289304788733, volume: 0.12145599527466035,
  height: 0.20348324514991187}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
