import json
d = json.load(open('bench/results.json'))
def mib(b): return f"{b/2**20:.1f} MiB"
for ref in d['reference']:
    size = ref['size']
    print(f"**{size.replace('x','×')}**: Reference takes {ref['frameMs']:.0f} ms a frame (the cloud alone {ref['cloudMs']:.0f} ms); the cloud covers {ref['cloudPixels']:,} pixels at t = 2 and {ref['animatedCloudPixels']:,} where the animated run ends.\n")
    print("| Quality | Noise | Level | Still: whole frame | Still: SSIM | Animated: whole frame | Animated: SSIM of the last frame | Bake |")
    print("| --- | --- | --- | ---: | ---: | ---: | ---: | ---: |")
    for r in d['runs']:
        if r['size'] != size: continue
        seen = r.get('levelsSeen')
        level = r['level']
        if seen:
            order = []
            for l in seen:
                if not order or order[-1] != l: order.append(l)
            level = ' → '.join(order)
        bake = f"{r['bake']['ms']:.0f} ms, {mib(r['bake']['bytes'])}" if r.get('bake') else ''
        print(f"| {r['quality'].capitalize()} | {r['noise']} | {level} | {r['still']['frameMs']:.0f} ms | {r['still']['ssim']:.3f} | {r['animated']['frameMs']:.1f} ms | {r['animated']['ssim']:.3f} | {bake} |")
    print()
print("| Basis | Cost a sample | Against Perlin | Spread over 7 rounds |")
print("| --- | ---: | ---: | ---: |")
p = d['bases'][0]['nsPerSample']
for b in d['bases']:
    print(f"| {b['basis']} | {b['nsPerSample']:.0f} ns | {b['nsPerSample']/p:.2f} × | {b['spread'][0]:.0f}–{b['spread'][1]:.0f} ns |")
print(d['date'], d['renderer'])
