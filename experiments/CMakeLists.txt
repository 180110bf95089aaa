# filled by later issues
