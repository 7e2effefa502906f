id: syn-4048
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1710
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1710
nodes:
- {id: 0, label: LEG_B, length: 0.19441312414469825, volume: 0.13938053097345132,
  height: 0.15591931216931218}
- {id: 1, label: ARM_B, length: 0.18406667402109597, volume: 0.10508849557522122,
  height: 0.7227513227513228}
- {id: 2, label: BODY_LEGS, length: 0.1396052214015986, volume: 0.38618485742379544,
  height: 0.4019129019129019}
- {id: 3, label: BODY, length: 0.019208381510062215, volume: 0.014749262536873154,
  height: 0.6124338624338624}
- {id: 4, label: HEAD, length: 0.07970472993155851, volume: 0.10140117994100294, height: 0.7611992945326278}
- {id: 5, label: LEG_A, length: 0.19715653047226112, volume: 0.1740412979351032, height: 0.18486451819785157}
- {id: 6, label: ARM_A, length: 0.18584533851872528, volume: 0.0791543756145526, height: 0.8037367724867724}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
