#!/usr/bin/env bash
# Makes what DDS Security needs for the venue stack (deploy/stacks/venue-*.yaml), so that nobody
# else on the venue network reads tiki's topics or drives our robots:
#   - the team's certificate authority (ca.pem; its key ca_key.pem stays with the team),
#   - an identity (certificate and key) for each host: vision, gpu, ai,
#   - the governance (governance.p7s): every domain closed to participants without an identity
#     of ours, discovery, liveliness and every topic's data encrypted,
#   - each host's permissions (HOST-permissions.p7s): it may read every topic and write only
#     what its processes publish (the GPU box cannot write a robot command); domains 0-230,
#   - each host's Cyclone DDS settings (HOST.xml), to add to its network configuration:
#     --dds_config=deploy/cyclonedds/venue.xml,OUT/HOST.xml
#
#   deploy/security/make-certs.sh OUT_DIR [VALID_DAYS]   (default 400 days)
#
# Every file is made anew; copy OUT_DIR/HOST* and ca.pem, governance.p7s to each host.
set -euo pipefail
out=${1:?usage: make-certs.sh OUT_DIR [VALID_DAYS]}
days=${2:-400}
command -v openssl >/dev/null || { echo "make-certs.sh: openssl is missing (apt-get install openssl)" >&2; exit 2; }
mkdir -p "$out"
out=$(cd "$out" && pwd)
cd "$out"

# What each host's processes write (idl/include/tiki/idl/topics.hpp); every host reports its status.
declare -A writes=(
  [vision]="vision/frame vision/geometry game/referee world/state"
  [gpu]="pass/map shot/map run/map"
  [ai]="decision/intent decision/debug skills/state control/command radio/feedback system/parameter"
)
hosts=(vision gpu ai)

ec=(-newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes)
openssl req -x509 "${ec[@]}" -keyout ca_key.pem -out ca.pem -days "$days" -subj "/O=tiki/CN=tiki team CA" 2>/dev/null
for h in "${hosts[@]}"; do
  openssl req "${ec[@]}" -keyout "$h-key.pem" -out "$h.csr" -subj "/O=tiki/CN=$h" 2>/dev/null
  openssl x509 -req -in "$h.csr" -CA ca.pem -CAkey ca_key.pem -CAcreateserial -out "$h.pem" -days "$days" 2>/dev/null
  rm "$h.csr"
done

sign() { openssl smime -sign -in "$1" -text -out "$2" -signer ca.pem -inkey ca_key.pem; }

cat > governance.xml <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>230</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
XML
sign governance.xml governance.p7s

not_before=$(date -u +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
for h in "${hosts[@]}"; do
  subject=$(openssl x509 -in "$h.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')
  topics=""
  for t in ${writes[$h]} system/status; do topics+="<topic>$t</topic>"; done
  cat > "$h-permissions.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <permissions>
    <grant name="$h">
      <subject_name>$subject</subject_name>
      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <publish><topics>$topics</topics></publish>
        <subscribe><topics><topic>*</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
  sign "$h-permissions.xml" "$h-permissions.p7s"
  cat > "$h.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<!-- DDS Security for the $h host (deploy/security/make-certs.sh); add it after the network's
     configuration: --dds_config=deploy/cyclonedds/venue.xml,$out/$h.xml -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <Security>
      <Authentication>
        <Library path="dds_security_auth" initFunction="init_authentication" finalizeFunction="finalize_authentication" />
        <IdentityCA>file:$out/ca.pem</IdentityCA>
        <IdentityCertificate>file:$out/$h.pem</IdentityCertificate>
        <PrivateKey>file:$out/$h-key.pem</PrivateKey>
      </Authentication>
      <AccessControl>
        <Library path="dds_security_ac" initFunction="init_access_control" finalizeFunction="finalize_access_control" />
        <PermissionsCA>file:$out/ca.pem</PermissionsCA>
        <Governance>file:$out/governance.p7s</Governance>
        <Permissions>file:$out/$h-permissions.p7s</Permissions>
      </AccessControl>
      <Cryptographic>
        <Library path="dds_security_crypto" initFunction="init_crypto" finalizeFunction="finalize_crypto" />
      </Cryptographic>
    </Security>
  </Domain>
</CycloneDDS>
XML
done
echo "make-certs.sh: the team CA, ${hosts[*]} identities, governance and permissions in $out"
