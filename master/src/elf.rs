//! A check of an FMU's shared library before `dlopen` maps it: a truncated or damaged ELF file
//! would make the loader map segments past the end of the file, and the first touch of such a page
//! kills the process with SIGBUS, with no message. Checked here (System V ABI, ELF-64 object file
//! format): the magic, 64-bit little-endian, type `ET_DYN`, machine x86-64, and that the program
//! headers and every segment's file bytes and the section headers lie inside the file.

/// Why `bytes` cannot be a loadable x86-64 shared library, or `None` when it can.
pub fn problem(bytes: &[u8]) -> Option<String> {
    let len = bytes.len() as u64;
    if bytes.len() < 64 || &bytes[..4] != b"\x7fELF" {
        return Some(format!(
            "not an ELF file ({} bytes{})",
            bytes.len(),
            if bytes.len() < 64 {
                ", shorter than an ELF header"
            } else {
                ""
            }
        ));
    }
    if bytes[4] != 2 || bytes[5] != 1 {
        return Some("not a 64-bit little-endian ELF file (linux64 needs x86-64)".into());
    }
    let u16_at = |o: usize| u16::from_le_bytes([bytes[o], bytes[o + 1]]);
    let u64_at = |o: usize| u64::from_le_bytes(bytes[o..o + 8].try_into().expect("8 bytes"));
    let e_type = u16_at(16);
    let e_machine = u16_at(18);
    if e_type != 3 {
        return Some(format!(
            "ELF type {e_type}, not a shared object (ET_DYN = 3)"
        ));
    }
    if e_machine != 62 {
        return Some(format!("ELF machine {e_machine}, not x86-64 (62)"));
    }
    let (phoff, shoff) = (u64_at(32), u64_at(40));
    let (phentsize, phnum) = (u64::from(u16_at(54)), u64::from(u16_at(56)));
    let (shentsize, shnum) = (u64::from(u16_at(58)), u64::from(u16_at(60)));
    if phnum == 0 || phentsize < 56 {
        return Some("no program headers".into());
    }
    let ph_end = phoff.checked_add(phentsize * phnum);
    if ph_end.is_none_or(|e| e > len) {
        return Some(format!(
            "truncated: the program headers end at byte {}, the file has {len}",
            ph_end.map_or("(overflow)".to_string(), |e| e.to_string())
        ));
    }
    for k in 0..phnum {
        let o = (phoff + k * phentsize) as usize;
        let p_type = u32::from_le_bytes(bytes[o..o + 4].try_into().expect("4 bytes"));
        let (p_offset, p_filesz) = (u64_at(o + 8), u64_at(o + 32));
        // PT_LOAD (1) and PT_DYNAMIC (2) are read by the loader.
        if matches!(p_type, 1 | 2) {
            let end = p_offset.checked_add(p_filesz);
            if end.is_none_or(|e| e > len) {
                return Some(format!(
                    "truncated: segment {k} ({}) needs the file's bytes up to {}, the file has {len}",
                    if p_type == 1 { "PT_LOAD" } else { "PT_DYNAMIC" },
                    end.map_or("(overflow)".to_string(), |e| e.to_string())
                ));
            }
        }
    }
    if shnum > 0 {
        let sh_end = shoff.checked_add(shentsize * shnum);
        if sh_end.is_none_or(|e| e > len) {
            return Some(format!(
                "truncated: the section headers end at byte {}, the file has {len}",
                sh_end.map_or("(overflow)".to_string(), |e| e.to_string())
            ));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_master_itself_passes_and_its_truncations_do_not() {
        // The test binary is an x86-64 ELF; as a position-independent executable it is ET_DYN.
        let me = std::fs::read(std::env::current_exe().unwrap()).unwrap();
        assert_eq!(
            me[16], 3,
            "Rust builds position-independent executables on linux64"
        );
        assert_eq!(problem(&me), None);
        for cut in [10, 63, 64, 200, me.len() / 2, me.len() - 1] {
            let p = problem(&me[..cut]);
            assert!(p.is_some(), "a cut at {cut} bytes is found");
        }
        assert!(problem(&me[..me.len() / 2]).unwrap().contains("truncated"));
        let mut other = me.clone();
        other[18] = 183; // aarch64
        assert!(problem(&other).unwrap().contains("not x86-64"));
        assert!(
            problem(b"MZ not an elf at all, but long enough to be one if it were ......").is_some()
        );
    }
}
