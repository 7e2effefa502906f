id: syn-4076
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2550
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2550
nodes:
- {id: 0, label: ARM_A, length: 0.10926861243948041, volume: 0.08703866985766469,
  height: 0.6753246753246753}
- {id: 1, label: BODY_LEGS, length: 0.1535435679770201, volume: 0.3601209220304824,
  height: 0.5974025974025974}
- {id: 2, label: BODY, length: 0.03139200972184792, volume: 0.046353445018264265,
  height: 0.7922077922077921}
- {id: 3, label: HEAD_UPARM, length: 0.08589339541825482, volume: 0.14283914850736867,
  height: 0.9090909090909092}
- {id: 4, label: LEG_A, length: 0.22812267528623587, volume: 0.12659025066129237,
  height: 0.19172932330827064}
- {id: 5, label: ARM_B, length: 0.1653519800147874, volume: 0.1007683587353571, height: 0.7408243929983058}
- {id: 6, label: LEG_B, length: 0.22642775914237345, volume: 0.1362892051895705, height: 0.22116119174942703}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
